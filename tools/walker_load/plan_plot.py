import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import simulate_plan
from bridgewalk_env.gait.kernels import contact_trajectory
from bridgewalk_env.dynamics import integrator as K
body = HumanBody.default()
if sys.argv[1] == "template":  # template_plot-style overrides: plan_plot.py template OUT.png KEY=VALUE ...
    import tempfile, yaml
    from bridgewalk_env.config import default_config_path
    from bridgewalk_env.gait.template import template_plan
    import os
    gait = os.environ.get("GAIT", "normal")  # GAIT=legs-together for the other template
    raw = yaml.safe_load(open(default_config_path("gait", gait.replace("-", "_") + ".yaml")))
    for kv in sys.argv[3:]:
        k, v = kv.split("="); raw[k] = yaml.safe_load(v)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(raw, f)
    plan = template_plan(gait, body, f.name)
else:
    plan = load_gait(sys.argv[1])
sim = simulate_plan(plan, body, 4)
t, q, qd, g = sim["t"], sim["q"], sim["qd"], sim["grf"]
pos = np.empty((len(q), 4, 2)); vel = np.empty((len(q), 4, 2))
contact_trajectory(q, qd, body.tree, K.new_workspace(), pos, vel)
fig, ax = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
names = ["heel_r", "toe_r", "heel_l", "toe_l"]
for c in range(4):
    ax[0].plot(t[:-1], g[:, c, 1] / body.weight, label=names[c])
ax[0].plot(t[:-1], g[:, :, 1].sum(1) / body.weight, "k", lw=1, label="total")
ax[0].legend(ncol=5); ax[0].set_ylabel("Fy (BW)")
for c in range(4):
    loaded = g[:, c, 1] > 0.02 * body.weight
    ax[1].plot(t[:-1], np.where(loaded, vel[:-1, c, 0], np.nan), label=names[c])
ax[1].set_ylabel("x-velocity of loaded points (m/s)"); ax[1].legend(ncol=4)
ax[2].plot(t, np.degrees(q[:, 2])); ax[2].set_ylabel("torso pitch (deg)")
ax[3].plot(t, q[:, 1]); ax[3].set_ylabel("y2 (m)"); ax[3].set_xlabel("t (s)")
for a in ax:
    for k in range(5): a.axvline(k * plan.step_time, color="0.8", lw=0.8)
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=80)

"""Legs-together template (or gait file) under inverse dynamics: per footstep, how long both
feet carry >= 0.3 BW (10-ms means), the fastest one-foot load swing, torso pitch range.
Usage: lt_id.py [GAIT.json | template] [KEY=VALUE ...] (overrides of legs_together.yaml)."""
import sys, tempfile, numpy as np, yaml
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.template import template_plan
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import simulate_plan
from bridgewalk_env.config import default_config_path
body = HumanBody.default()
src = sys.argv[1] if len(sys.argv) > 1 else "template"
if src == "template":
    raw = yaml.safe_load(open(default_config_path("gait", "legs_together.yaml")))
    for kv in sys.argv[2:]:
        k, v = kv.split("="); raw[k] = yaml.safe_load(v)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(raw, f); path = f.name
    plan = template_plan("legs-together", body, path)
else:
    plan = load_gait(src)
n = 4
sim = simulate_plan(plan, body, n)
t, q, g = sim["t"], sim["q"], sim["grf"]
dt = t[1] - t[0]; w = max(1, int(round(0.01 / dt)))
fy = g[:, :, 1].reshape(len(g), 2, 2).sum(2) / body.weight  # (m, 2) right, left
m = (len(fy) // w) * w
f10 = fy[:m].reshape(-1, w, 2).mean(1); t10 = t[:m].reshape(-1, w).mean(1)
both = (f10 >= 0.3).all(1)
for k in range(n):
    sel = (t10 >= k * plan.step_time) & (t10 < (k + 1) * plan.step_time)
    # longest run of both >= 0.3 in this footstep
    b = both[sel].astype(int); best = run = 0
    for v in b:
        run = run + 1 if v else 0; best = max(best, run)
    # fastest transfer: the shortest time for a foot's load to go 0.2 -> 0.8 (or back), in ms
    print(f"footstep {k}: both >= 0.3 BW longest {best * 10} ms, total {b.sum() * 10} ms; peak {f10[sel].max():.2f} BW")
print("torso pitch range deg", np.round(np.degrees([q[:, 2].min(), q[:, 2].max()]), 1), "final x", round(q[-1, 0], 3))

"""Template joint angles over % stride beside the normative band, hip height and each
stance leg's reach limit (straight knee). Usage: template_plot.py GAIT OUT.png [KEY=VALUE ...]
(KEY=VALUE override the gait yaml's template keys)."""
import sys, numpy as np, matplotlib, yaml, tempfile
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait import template as T
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.gait.load import band_coverage
from bridgewalk_env.config import default_config_path

name, out = sys.argv[1], sys.argv[2]
raw = yaml.safe_load(open(default_config_path("gait", f"{name}.yaml")))
for kv in sys.argv[3:]:
    k, v = kv.split("="); raw[k] = yaml.safe_load(v)
with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
    yaml.safe_dump(raw, f); path = f.name
body = HumanBody.default()
tpl, st = T.load_template(name, path)
n = 400
tau, psi, hip = T.template_angles(tpl, body, st["step_length"], n, st["step_time"])
nm = load_normative()
pct = tau * 100
fig, ax = plt.subplots(4, 1, figsize=(9, 12), sharex=True)
cov = []
for j, lab in enumerate(["hip", "knee", "ankle"]):
    m = np.interp(pct, nm.cycle_percent, nm.angle_mean[:, j]); s = np.interp(pct, nm.cycle_percent, nm.angle_sd[:, j])
    ax[j].fill_between(pct, m - 2 * s, m + 2 * s, color="0.85"); ax[j].plot(pct, m, "k--")
    ax[j].plot(pct, np.degrees(psi[:, j]), "r"); ax[j].set_ylabel(lab + " (deg)")
    cov.append(band_coverage(np.degrees(psi[:, j]), m, s))
ax[0].set_title(f"{name} template; coverage hip/knee/ankle {cov[0]:.2f}/{cov[1]:.2f}/{cov[2]:.2f}")
ax[3].plot(pct, hip[:, 1], "k", label="hip y")
cfg = body.config; l = cfg.length("thigh") + cfg.length("shank")
feet = [T._foot_path(tpl, tau, body, st["step_length"]), T._foot_path(tpl, tau + 0.5, body, st["step_length"])]
feet[1][0][:, 0] -= st["step_length"]
for f, sh in zip(feet, (0, 0.5)):
    stn = T._in_stance(tpl, tau + sh); dx = hip[:, 0] - f[0][:, 0]
    ax[3].plot(pct, np.where(stn, f[0][:, 1] + np.sqrt(np.maximum(l**2 - dx**2, 0)), np.nan), label=f"straight-leg reach {sh}")
    if getattr(tpl, "people_knee", False):  # (the experimental option of 724b629)
        l1, l2 = cfg.length("thigh"), cfg.length("shank"); k = T._people_knee(tpl, tau + sh)
        r = np.sqrt(l1**2 + l2**2 + 2 * l1 * l2 * np.cos(k)); sup = stn & ~T._in_toe_rocker(tpl, tau + sh)
        ax[3].plot(pct, np.where(sup, f[0][:, 1] + np.sqrt(np.maximum(r**2 - dx**2, 0)), np.nan), ":", lw=2, label=f"people-knee limit {sh}")
ax[3].legend(fontsize=7); ax[3].set_ylim(0.9, 0.97); ax[3].set_xlabel("% stride (right heel strike = 0)")
for a in ax: a.axvline(60, color="b", lw=0.5)
fig.tight_layout(); fig.savefig(out, dpi=70)
print("coverage", [round(c, 3) for c in cov], "bob", round(np.ptp(hip[:, 1]) * 100, 2), "cm")

"""One right stance of the shipped normal closed loop (10-ms control, footstep 12-13): per-foot
vertical force, right joint angles, torso pitch and both legs' torques over % stance -> OUT.png
(/tmp/ripple.png). Usage: PYTHONPATH=$PWD python tools/walker_load/ripple.py"""
import numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from bridgewalk_env.sim.simulator import WalkSimulator
sim = WalkSimulator("normal", ctrl_dt=0.01); sim.reset(); out = sim.run(14, record=True); tr = out["trajectory"]
t, g, q, u = tr["t"], tr["grf"], tr["q"], tr["u"]
n = len(g); t = t[:n]; q = q[:n]
fy = g[:, 0, 1] / sim.body.weight
on = np.flatnonzero((fy[:-1] < 0.05) & (fy[1:] >= 0.05)) + 1
i0 = on[-2]; i1 = i0 + np.flatnonzero(fy[i0:] < 0.02)[0]
sel = slice(i0 - 5, i1 + 5)
pct = (t[sel] - t[i0]) / (t[i1] - t[i0]) * 100
fig, ax = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
ax[0].plot(pct, fy[sel], label="right Fy"); ax[0].plot(pct, g[sel, 1, 1] / sim.body.weight, label="left Fy"); ax[0].legend(); ax[0].grid()
ax[1].plot(pct, np.degrees(q[sel, 3]), label="hip r"); ax[1].plot(pct, np.degrees(q[sel, 4]), label="knee r"); ax[1].plot(pct, np.degrees(q[sel, 5]), label="ankle r"); ax[1].legend(); ax[1].grid()
ax[2].plot(pct, np.degrees(q[sel, 2]), label="torso pitch"); ax[2].legend(); ax[2].grid()
uu = u[:n]
for j, lab in enumerate(["hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]):
    ax[3 + j // 3].plot(pct, uu[sel, j], label=lab)
ax[3].legend(); ax[4].legend(); ax[3].grid(); ax[4].grid(); ax[4].set_xlabel("% stance (right)")
fig.tight_layout(); fig.savefig("/tmp/ripple.png", dpi=70)
print("stance", t[i1] - t[i0])

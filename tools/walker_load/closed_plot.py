"""Closed loop (baseline, rigid ground): per-foot vertical and horizontal force, the hip/knee/ankle torques
of both legs and the plan-tracking error of the right leg over footsteps 10-14.
Usage: closed_plot.py OUT.png"""
import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from bridgewalk_env.sim.simulator import WalkSimulator
import os
sim = WalkSimulator("normal", ctrl_dt=float(os.environ.get("CTRL_DT", "0.01"))); sim.reset(); out = sim.run(16, record=True); tr = out["trajectory"]
t, g, u, q = tr["t"], tr["grf"], tr["u"], tr["q"]
T = sim.plan.step_time; sel = (t[:len(g)] > 10 * T) & (t[:len(g)] < 14 * T)
fig, ax = plt.subplots(4, 1, figsize=(11, 12), sharex=True)
names = ["right", "left"]  # the record holds per-foot forces at the control rate
for c in range(2):
    ax[0].plot(t[:len(g)][sel], g[sel, c, 1] / sim.body.weight, label=names[c])
ax[0].plot(t[:len(g)][sel], g[sel, :, 1].sum(1) / sim.body.weight, "k", lw=1, label="total"); ax[0].legend(ncol=5); ax[0].set_ylabel("Fy (BW)")
for c in range(2):
    ax[1].plot(t[:len(g)][sel], g[sel, c, 0] / sim.body.weight, label=names[c])
ax[1].set_ylabel("Fx (BW)")
tu = t[:len(u)]; su = (tu > 10 * T) & (tu < 14 * T)
for j, lab in enumerate(["hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]):
    ax[2 + j // 3].plot(tu[su], u[su, j], label=lab)
ax[2].legend(ncol=3); ax[3].legend(ncol=3); ax[2].set_ylabel("u right (N m)"); ax[3].set_ylabel("u left (N m)")
for a in ax:
    for k in range(10, 15): a.axvline(k * T, color="0.8", lw=0.8)
fig.tight_layout(); fig.savefig(sys.argv[1], dpi=75)

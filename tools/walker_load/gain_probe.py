"""Closed loop of the normal gait with gains changed by KEY=VALUE (kp.hip=..., balance.torso_kd=...):
n_maxima, DLF4 and the feet's horizontal-force chatter in double support.
PYTHONPATH=$PWD python tools/walker_load/gain_probe.py KEY=VALUE ..."""
import sys, numpy as np
from dataclasses import replace
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.gait.load import gait_load, person_measures
g = load_baseline_gains("normal")
for kv in sys.argv[1:]:
    k, v = kv.split("="); grp, name = k.split(".")
    sub = getattr(g, grp); sub = replace(sub, **{name: type(getattr(sub, name))(float(v))}); g = replace(g, **{grp: sub})
import os
sim = WalkSimulator("normal", gains=g, ctrl_dt=float(os.environ.get("CTRL_DT", "0.001"))); sim.reset(); out = sim.run(30, record=True); tr = out["trajectory"]
W = sim.body.weight
print(sys.argv[1:], "steps", out["steps_completed"], out.get("fall_reason"))
if out["steps_completed"] >= 30:
    m = person_measures(gait_load(tr["t"], tr["q"], tr["grf"], W))
    fy, fx = tr["grf"][:, :, 1], tr["grf"][:, :, 0]
    ds = (fy > 0.02 * W).all(1)
    h = sim.ctrl_dt if hasattr(sim, "ctrl_dt") else 0.001
    k = max(1, int(round(0.025 / h)))
    smooth = np.apply_along_axis(lambda c: np.convolve(c, np.ones(k) / k, mode="same"), 0, fx)
    d = (fx - smooth)[ds]  # chatter: the force less its 25-ms running mean
    print("  n_maxima %.0f dlf4 %.3f dlf3 %.3f; DS Fx chatter RMS %.3f BW; peaks %.2f/%.2f trough %.2f" % (
        m["n_maxima"], m["dlf4"], m["dlf3"], np.sqrt((d ** 2).mean()) / W, m["peak1"], m["peak2"], m["trough"]))

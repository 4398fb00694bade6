import sys, json, numpy as np
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
import os
sim = WalkSimulator("normal", ctrl_dt=float(os.environ.get("CTRL_DT", "0.01")))
ok = []
for seed in [None] + list(range(20)):
    sim.reset(seed=seed, perturb=seed is not None); out = sim.run(30, record=True)
    if seed is None:
        tr = out["trajectory"]
        print("nominal", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 3), "step", round(out["step_length_mean"], 3), "cadence", round(out.get("cadence", 0), 1))
        r = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
        m, d = person_measures(r), person_deficits(r)
        for k in m: print(f"  {k:24s} {float(m[k]):8.3f}  deficit {d[k]:.2f}")
    else:
        ok.append(out["steps_completed"] >= 30)
print("perturbed starts completing 30:", sum(ok), "/ 20")

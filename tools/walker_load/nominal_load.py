"""The nominal closed loop's load measures (normal gait, 30 footsteps) for gains from a tune
record, without writing baseline.yaml. Usage: nominal_load.py TUNE.json [...]"""
import sys, json
from bridgewalk_env.control.baseline import BaselineGains, load_baseline_gains
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
import bridgewalk_env.sim.tune as T
import numpy as np

if __name__ == "__main__":
    for path in sys.argv[1:]:
        rec = json.load(open(path))
        gains = T.gains_from_vector(np.array([rec["gains"][k] for k in T.GAIN_NAMES]), load_baseline_gains("normal"))
        sim = WalkSimulator("normal", gains=gains); sim.reset(); out = sim.run(30, record=True); tr = out["trajectory"]
        r = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
        m, d = person_measures(r), person_deficits(r)
        print(path, out["steps_completed"], "footsteps;", ", ".join(f"{k} {float(m[k]):.3f}" for k in m if d[k] > 0 or k in ("dlf2", "dlf3", "dlf4", "n_maxima", "trough")))

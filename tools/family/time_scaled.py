"""Walk a plan time-scaled to other paces with given gains, judged as check_between.py does
(tools/family/README.md: the gains switch's midpoint).

PYTHONPATH=$PWD python tools/family/time_scaled.py PLAN GAINS WALKED_PACE PACE [PACE ...]
(PLAN a gait name or file, GAINS a key of configs/control/baseline.yaml, WALKED_PACE the plan's
walked pace with them, Hz): per pace the footsteps, walked pace, perturbed starts of 10 and the
load measures outside people's bands.
"""
import sys
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.human.similarity import Similarity
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.sim.pedestrian import walked_pace
from bridgewalk_env.sim.simulator import WalkSimulator
plan0 = load_gait(sys.argv[1]); gains = load_baseline_gains(sys.argv[2]); f0 = float(sys.argv[3])
for pace in map(float, sys.argv[4:]):
    plan = plan0.scaled(Similarity(), pace / f0); sim = WalkSimulator(plan, gains=gains); out = sim.run(30, record=True); ok = 0
    tr = out["trajectory"]
    if out["steps_completed"] == 30:
        rep = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative()); m, d = person_measures(rep), person_deficits(rep)
        outside = " ".join(f"{k}={float(m[k]):.3f}" for k in m if d[k] > 0) or "none"
    else: outside = "fell"
    for k in range(10):
        sim.reset(seed=k, perturb=True); ok += sim.run(30)["steps_completed"] >= 30
    print(pace, out["steps_completed"], round(walked_pace(out), 4), ok, outside, flush=True)

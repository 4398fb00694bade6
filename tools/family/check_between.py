"""Walk the family between its anchors: issue 15's load measures outside people's bands.

PYTHONPATH=$PWD python tools/family/check_between.py PACE [PACE ...]

For each pace (reference body, normal gait): walked pace and footsteps of 30 from the nominal
start, 10 perturbed starts, step length, and every acceptance measure with a deficit (outside
people's band) with its value.
"""
import sys

from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.sim.pedestrian import walked_pace
from bridgewalk_env.sim.simulator import WalkSimulator

normative = load_normative()
for pace in [float(a) for a in sys.argv[1:]]:
    sim = WalkSimulator("normal", pedestrian={"pace": pace})
    out = sim.run(30, record=True)
    if out["steps_completed"] < 30:  # a fall: no load measures
        print(f"asked {pace:.4f} fell after {out['steps_completed']} footsteps ({out.get('fall_reason')})", flush=True)
        continue
    tr = out["trajectory"]
    rep = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=normative)
    m, d = person_measures(rep), person_deficits(rep)
    ok = 0
    for seed in range(10):
        sim.reset(seed=seed, perturb=True)
        ok += sim.run(30)["steps_completed"] >= 30
    outside = " ".join(f"{k}={float(m[k]):.3f}" for k in m if d[k] > 0) or "none"
    print(f"asked {pace:.4f} walked {walked_pace(out):.4f} footsteps {out['steps_completed']} perturbed {ok}/10 "
          f"step {out['step_length_mean']:.3f}; outside people: {outside}", flush=True)

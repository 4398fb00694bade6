"""Walk one plan with a mix of two gain sets: (1 - s) A + s B for each s (tools/family/README.md,
"Two gain sets, and a gains switch").

PYTHONPATH=$PWD python tools/family/gains_mix.py PLAN GAINS_A GAINS_B S [S ...]
(PLAN a gait name or file, GAINS_* keys of configs/control/baseline.yaml): per s the footsteps of
30 from the nominal start, the walked pace and how many of 10 perturbed starts walk 30.
"""
import sys
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.control.baseline import load_baseline_gains, interpolate_gains
from bridgewalk_env.sim.pedestrian import walked_pace
from bridgewalk_env.sim.simulator import WalkSimulator
plan = load_gait(sys.argv[1]); a, b = load_baseline_gains(sys.argv[2]), load_baseline_gains(sys.argv[3])
for s in map(float, sys.argv[4:]):
    g = interpolate_gains([a, b], [1 - s, s]); sim = WalkSimulator(plan, gains=g); out = sim.run(30); ok = 0
    for k in range(10):
        sim.reset(seed=k, perturb=True); ok += sim.run(30)["steps_completed"] >= 30
    print(s, out["steps_completed"], walked_pace(out), ok, flush=True)

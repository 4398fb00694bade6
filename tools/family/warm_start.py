"""A warm start for a family anchor at another pace: the shipped plan stretched.

PYTHONPATH=$PWD python tools/family/warm_start.py SOURCE PACE OUT.json
  SOURCE: normal | legs-together (the family's anchor of that gait) or a gait file (e.g. the
  nearest anchor built before; its walked pace is measured: 30 footsteps, shipped gains);
  PACE: target walked pace, Hz (heel strikes per second, reference body).

The footstep T is the source's divided by the pace ratio r = PACE / walked pace, the
step length the anchor's times r (the walk ratio, step length / cadence, about constant over
speeds: Sekiya & Nagasaki 1998), the hip's supporting points stretched about their stride
mean by r (the legs' spread sets the step), knee and ankle kept, the torso's forward speed
r² times the anchor's and its vertical and pitch rates r times. Not a gait yet: polish it
(bridgewalk gait optimize --start OUT.json --maxiter 0 --polish N, then
tools/walker_load/polish_closed.py) and judge it (tools/walker_load/accept_plan.py).
"""
import sys
from dataclasses import replace

import numpy as np

from bridgewalk_env.gait.family import GaitFamily
from bridgewalk_env.gait.inverse_dynamics import plan_landings
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.gait.library import load_gait, save_gait
from bridgewalk_env.sim.pedestrian import walked_pace
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.human import HumanBody


def stretched(source: str, pace: float):
    if source.endswith(".json"):
        plan = load_gait(source)
        walked = walked_pace(WalkSimulator(plan, gains=load_baseline_gains(plan.name)).run(30))
    else:
        family = GaitFamily.load(source)
        anchor = next(a for a in family.anchors if a.plan == family.gait)
        plan, walked = anchor.load_plan(), anchor.walked_pace
    r = pace / walked
    pts = plan.points.copy()
    mean = pts[:, 0].mean()
    pts[:, 0] = mean + r * (pts[:, 0] - mean)
    y, phi, xd, yd, phid = plan.torso
    out = replace(plan, step_time=plan.step_time / r, step_length=plan.step_length * r, points=pts,
                  torso=np.array([y, phi, xd * r * r, yd * r, phid * r]))
    body = HumanBody.default()
    return replace(out, touchdowns=plan_landings(out, body)), plan


if __name__ == "__main__":
    source, pace, path = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    plan, base = stretched(source, pace)
    record = dict(base.meta["optimisation"])
    record["warm_start"] = {"from": source, "pace": pace, "script": "tools/family/warm_start.py"}
    save_gait(plan, record, path)
    print(f"{path}: T {plan.step_time:.4f} s, a {plan.step_length:.4f} m, touchdowns {plan.touchdowns}")

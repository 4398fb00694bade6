"""Feed-forward without the double-support fight (issue 15's ripple, prototype).

Under inverse dynamics (the prescribed-joint run behind ``feedforward_table``) the two
planted feet push against each other through the pads: antisymmetric horizontal forces
that change no torso acceleration but need opposed hip torques (up to -220 N m at the stance
hip). When the closed loop lifts the trailing foot a few ms early, the stance hip's share
is unopposed: the ripple on the first hump.

Here each double-support sample's horizontal point forces are re-split: the total Fx kept,
shared between the loaded points in proportion to their vertical force (every point's force
then points along the resultant: no internal squeeze). The feet's points lie at ground level
(within the pads' few mm), so the total force and, to ~1 N m, the moment on the body are
kept: the torso accelerations stay, and the joint torques change by u' = u - (J_c^T df)_psi.

PYTHONPATH=$PWD python tools/walker_load/ds_split.py [MODE]     MODE: report (default) | accept
  report: the fight before/after (hip torques in double support, per-foot Fx)
  accept: accept.py's closed-loop measures with the re-split table (monkeypatched)
"""
import os
import sys

import numpy as np

import bridgewalk_env.sim.simulator as S
from bridgewalk_env.gait.inverse_dynamics import simulate_plan
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.inverse_dynamics import without_squeeze

ORIGINAL = S.feedforward_table


def table(plan, body, dt, skip=0, double_support="pads"):
    """feedforward_table with the double-support squeeze removed (the library's "load")."""
    return ORIGINAL(plan, body, dt, skip, "load")


def resplit(body, q, grf):
    u, f = without_squeeze(body, q, grf, np.zeros((len(grf), 6)))
    return u, f[:, :, 0]


def report():
    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.gait.library import load_gait

    body, plan = HumanBody.default(), load_gait("normal")
    skip = load_baseline_gains("normal").feedforward_from
    old, new = ORIGINAL(plan, body, 1e-3, skip), table(plan, body, 1e-3, skip)
    sim = simulate_plan(plan, body, skip + 2.0, 1e-3)
    n = int(round(plan.step_time / 1e-3))
    g = sim["grf"][skip * n:(skip + 2) * n]
    fy = g[:, :, 1].reshape(-1, 2, 2).sum(2)
    ds = (fy > 1.0).all(1)
    _, fxn = resplit(body, sim["q"][skip * n:(skip + 2) * n], g)
    fx_old = g[:, :, 0].reshape(-1, 2, 2).sum(2)
    fx_new = fxn.reshape(-1, 2, 2).sum(2)
    W = body.weight
    print(f"double support: {ds.mean() * 100:.1f} % of the stride")
    print(f"DS opposite push (|Fx_r - Fx_l| / 2, RMS): {np.sqrt(np.mean(((fx_old[ds, 0] - fx_old[ds, 1]) / 2) ** 2)) / W:.3f}"
          f" -> {np.sqrt(np.mean(((fx_new[ds, 0] - fx_new[ds, 1]) / 2) ** 2)) / W:.3f} BW")
    print(f"right hip u_ff: range {old[:, 0].min():.0f}..{old[:, 0].max():.0f} -> {new[:, 0].min():.0f}..{new[:, 0].max():.0f} N m")
    for j, name in enumerate(("hip", "knee", "ankle")):
        d = new[:, j] - old[:, j]
        print(f"  {name}: max |change| {np.abs(d).max():.0f} N m, max |du/dt| {np.abs(np.diff(old[:, j])).max():.0f}"
              f" -> {np.abs(np.diff(new[:, j])).max():.0f} N m per ms")


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else "report"
    if mode == "report":
        report()
    else:
        S.feedforward_table = table
        sys.argv = [sys.argv[0]]
        here = os.path.dirname(os.path.abspath(__file__))
        exec(compile(open(os.path.join(here, "accept.py")).read(), "accept.py", "exec"))

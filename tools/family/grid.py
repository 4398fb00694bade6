"""Issue 16's acceptance grid: pedestrians of every size and pace walked by the baseline.

PYTHONPATH=$PWD python tools/family/grid.py OUT.json [--workers N]

For every mass {50, 75, 100, 120} kg × height {1.55, 1.75, 1.95} m × pace {1.6, 1.9, 2.2} Hz
(all 36) the normal gait's pedestrian (``WalkSimulator("normal", pedestrian=...)``):

- refused or built (a pace the family cannot walk at that height is refused, with its message);
- 30 footsteps on rigid ground from the nominal start: footsteps, walked pace (heel strikes
  per second) against the asked (± 3 %), step length, speed, and issue 15's load measures
  after the first 4 footsteps with their deficits (0 = inside people's band);
- 20 seeded perturbed starts completing 30 footsteps (need ≥ 18);
- a crossing of the nominal 10 Hz bridge from the nominal start.

Writes OUT.json (atomically) and prints one line per pedestrian.
"""
from __future__ import annotations

import argparse
import itertools
from concurrent.futures import ProcessPoolExecutor

MASSES = (50.0, 75.0, 100.0, 120.0)
HEIGHTS = (1.55, 1.75, 1.95)
PACES = (1.6, 1.9, 2.2)
PERTURBED = 20


def judge(args) -> dict:
    mass, height, pace = args
    from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
    from bridgewalk_env.gait.normative import load_normative
    from bridgewalk_env.sim.man_bridge import ManBridgeSimulator
    from bridgewalk_env.sim.pedestrian import walked_pace
    from bridgewalk_env.sim.simulator import WalkSimulator

    ped = {"mass": mass, "height": height, "pace": pace}
    row = {"pedestrian": ped}
    try:
        sim = WalkSimulator("normal", pedestrian=ped)
    except ValueError as exc:
        return {**row, "refused": str(exc)}
    out = sim.run(30, record=True)
    tr = out.pop("trajectory")
    row.update(steps=out["steps_completed"], fell=out["fell"], walked_pace=walked_pace(out),
               step_length=out["step_length_mean"], speed=out["speed"])
    row["pace_error"] = None if row["walked_pace"] is None else row["walked_pace"] / pace - 1.0
    try:
        rep = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
        row["load"] = {k: float(v) for k, v in person_measures(rep).items()}
        row["deficits"] = {k: float(v) for k, v in person_deficits(rep).items()}
    except ValueError as exc:
        row["load"] = {"error": str(exc)}
    ok = 0
    for seed in range(PERTURBED):
        sim.reset(seed=seed, perturb=True)
        ok += sim.run(30)["steps_completed"] >= 30
    row["perturbed_ok"] = ok
    bridge = ManBridgeSimulator("normal", compliance=1.0, pedestrian=ped)
    n = int((bridge.deck_end - bridge.start_x) / bridge.plan.step_length) + 6
    bridge.run(n)
    row["crosses_10hz"] = bool(bridge.q[0] > bridge.deck_end and not bridge.fall_reason)
    return row


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--workers", type=int, default=1)
    a = ap.parse_args()
    jobs = list(itertools.product(MASSES, HEIGHTS, PACES))
    with ProcessPoolExecutor(a.workers) as pool:
        rows = list(pool.map(judge, jobs))
    for r in rows:
        p = r["pedestrian"]
        head = f"{p['mass']:5.0f} kg {p['height']:.2f} m {p['pace']:.1f} Hz"
        if "refused" in r:
            print(head, "refused:", r["refused"][:90])
            continue
        bad = [k for k, v in r.get("deficits", {}).items() if v > 0]
        print(head, f"{r['steps']} steps, pace {r['walked_pace']:.3f} ({100 * r['pace_error']:+.1f} %), "
              f"{r['perturbed_ok']}/{PERTURBED}, 10 Hz {'crossed' if r['crosses_10hz'] else 'FAILED'}, "
              f"outside people: {', '.join(bad) or 'none'}")
    from bridgewalk_env.io import write_json

    write_json(a.out, {"grid": {"mass": MASSES, "height": HEIGHTS, "pace": PACES}, "perturbed_starts": PERTURBED,
                       "rows": rows})


if __name__ == "__main__":
    main()

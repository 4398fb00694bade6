"""Issue 15's acceptance on the knee-band candidate normal walker: its closed-loop load is a person's.

The candidate (``tools/walker_load/knee_b2.json`` walked with the gains of
``tune_knee_k5.json``; docs/gait.md, "Status": not yet shipped, the shipped q9 walker is outside
the knee band) with its baseline, rigid ground, the nominal start, 30 footsteps, 10-ms
means, the first 4 footsteps left out (``gait.load.gait_load``): every measure inside the
band of ``gait.load.PERSON_BANDS`` (stance and double support, the per-foot M-shape and its
local maxima, the mean and the harmonics of the total force, the torso bob, the hip, knee and
ankle inside Fukuchi's mean ± 2 SD over ≥ 90 % of the stride), the footstep at the paper's
0.55 m ± 5 %, and ≥ 19 of 20 perturbed starts walking 30 footsteps. The bands and their
sources are in ``docs/gait.md``; ``tools/walker_load/accept_plan.py knee_b2.json tune_knee_k5.json``
(FF_DS=load) prints the same measures.
"""

from pathlib import Path

import pytest

from bridgewalk_env.control.baseline import load_tuned_gains
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.sim.simulator import WalkSimulator

TOOLS = Path(__file__).resolve().parents[2] / "tools" / "walker_load"


def _candidate() -> WalkSimulator:
    return WalkSimulator(load_gait(TOOLS / "knee_b2.json"), gains=load_tuned_gains(TOOLS / "tune_knee_k5.json"), ctrl_dt=0.01)


@pytest.fixture(scope="module")
def normal():
    sim = _candidate()
    sim.reset()
    return sim, sim.run(30, record=True)


def test_the_nominal_walk_loads_the_ground_like_a_person(normal):
    sim, out = normal
    assert out["steps_completed"] == 30, out["fall_reason"]
    assert out["step_length_mean"] == pytest.approx(0.55, rel=0.05)
    tr = out["trajectory"]
    report = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
    measures = person_measures(report)
    outside = {k: round(measures[k], 4) for k, d in person_deficits(report).items() if d > 0}
    assert not outside, f"outside people's bands: {outside}"


def test_perturbed_starts_walk_on():
    sim = _candidate()
    done = 0
    for seed in range(20):
        sim.reset(seed=seed, perturb=True)
        done += sim.run(30)["steps_completed"] >= 30
    assert done >= 19

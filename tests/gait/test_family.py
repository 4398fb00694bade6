"""The gait family: its record against the closed loop, locating a pace, interpolating anchors."""

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from bridgewalk_env.control.baseline import interpolate_gains, load_baseline_gains
from bridgewalk_env.gait import GAITS
from bridgewalk_env.gait.family import PACE_MARGIN, SWITCH_MARGIN, Anchor, GaitFamily, _interpolate
from bridgewalk_env.gait.library import check_foot_model, load_gait
from bridgewalk_env.human import HumanBody
from bridgewalk_env.human.pedestrian import Pedestrian
from bridgewalk_env.human.similarity import Similarity
from bridgewalk_env.sim.pedestrian import walked_pace
from bridgewalk_env.sim.simulator import WalkSimulator


@pytest.mark.parametrize("gait", GAITS)
def test_each_anchors_recorded_pace_is_the_closed_loops(gait):
    family = GaitFamily.load(gait)
    for a in family.anchors:
        sim = WalkSimulator(a.load_plan(), gains=load_baseline_gains(a.gains))
        out = sim.run(30)
        assert out["steps_completed"] == 30
        assert walked_pace(out) == pytest.approx(a.walked_pace, rel=1e-9)


def test_locate_and_pace_range():
    fam = GaitFamily.load("normal")
    shipped = [i for i, a in enumerate(fam.anchors) if a.plan == "normal"]
    (w,), ratio = fam.locate(Pedestrian())  # the reference pedestrian: the shipped anchor alone
    assert w == (shipped[0], 1.0) and ratio == 1.0
    plan, shipped_plan = fam.plan(Pedestrian(), Similarity()), load_gait("normal")
    assert np.array_equal(plan.parameters, shipped_plan.parameters) and plan.step_time == shipped_plan.step_time
    lo, hi = fam.pace_range(1.8)
    f0, f1 = fam.anchors[0].walked_pace, fam.anchors[-1].walked_pace
    assert lo == pytest.approx(f0 * (1 - PACE_MARGIN)) and hi == pytest.approx(f1 * (1 + PACE_MARGIN))
    assert fam.pace_range(1.6)[0] == pytest.approx(lo * math.sqrt(1.8 / 1.6))
    tall = math.sqrt(1.8 / 1.95)  # the top of the family at 1.80 m is beyond Pedestrian's 2.4 Hz
    _, ratio = fam.locate(Pedestrian(height=1.95, pace=tall * f1 * (1 + 0.5 * PACE_MARGIN)))
    assert ratio == pytest.approx(1 + 0.5 * PACE_MARGIN)
    if len(fam.anchors) > 1:  # between two anchors: their weights, no time-scaling
        mid = 0.5 * (fam.anchors[0].walked_pace + fam.anchors[1].walked_pace)
        weights, ratio = fam.locate(Pedestrian(pace=mid))
        assert ratio == 1.0 and [i for i, _ in weights] == [0, 1] and weights[1][1] == pytest.approx(0.5)
    with pytest.raises(ValueError, match=r"at this height it walks \d\.\d{3}-\d\.\d{3} Hz"):
        fam.locate(Pedestrian(height=1.95, pace=tall * hi * 1.001))


def test_a_gains_switch_is_not_mixed(tmp_path):
    """Neighbouring anchors with different gains: the nearer walked faster or slower, never a mix;
    a switch wider than 2 SWITCH_MARGIN is refused."""
    fam = GaitFamily.load("normal")
    switches = [i for i in range(len(fam.anchors) - 1) if fam.anchors[i].gains != fam.anchors[i + 1].gains]
    assert switches  # the shipped family has one (the slow anchors' gains to the shipped ones)
    for i in switches:
        fa, fb = fam.anchors[i].walked_pace, fam.anchors[i + 1].walked_pace
        for pace, j in ((fa + 0.3 * (fb - fa), i), (fa + 0.7 * (fb - fa), i + 1)):
            weights, ratio = fam.locate(Pedestrian(pace=pace))
            assert weights == ((j, 1.0),) and ratio == pytest.approx(pace / fam.anchors[j].walked_pace)
    f0 = fam.anchors[0].walked_pace
    path = tmp_path / "family.json"
    path.write_text(json.dumps({"format": "bridgewalk-gait-family", "version": 1,
                                "reference": {"mass": 75.0, "height": 1.8, "gravity": 9.81},
                                "gaits": {"normal": {"anchors": [
                                    {"plan": "normal", "gains": "normal", "walked_pace": f0},
                                    {"plan": "normal", "gains": "normal_k155", "walked_pace": f0 * (1 + 2.5 * SWITCH_MARGIN)}]}}}))
    with pytest.raises(ValueError, match="different gains"):
        GaitFamily.load("normal", path)


def _two_anchor_family(tmp_path):
    """A synthetic family: the shipped plan and a copy 5 % faster, stored as files."""
    from bridgewalk_env.gait.library import save_gait

    base = load_gait("normal")
    fast = base.scaled(Similarity(), 1.05)
    save_gait(fast, base.meta["optimisation"], tmp_path / "fast.json")
    f0 = GaitFamily.load("normal").anchors[0].walked_pace
    data = {"format": "bridgewalk-gait-family", "version": 1,
            "reference": {"mass": 75.0, "height": 1.8, "gravity": 9.81},
            "gaits": {"normal": {"anchors": [{"plan": "normal", "gains": "normal", "walked_pace": f0},
                                             {"plan": str(tmp_path / "fast.json"), "gains": "normal",
                                              "walked_pace": 1.05 * f0}]}}}
    (tmp_path / "family.json").write_text(json.dumps(data))
    return GaitFamily.load("normal", tmp_path / "family.json"), base, fast


def test_between_two_anchors_the_plan_is_their_linear_interpolation(tmp_path):
    fam, base, fast = _two_anchor_family(tmp_path)
    f0 = fam.anchors[0].walked_pace
    ped = Pedestrian(pace=1.02 * f0)
    weights, ratio = fam.locate(ped)
    assert ratio == 1.0 and [i for i, _ in weights] == [0, 1]
    assert weights[1][1] == pytest.approx(0.4)
    plan = fam.plan(ped, Similarity())
    assert plan.step_time == pytest.approx(0.6 * base.step_time + 0.4 * fast.step_time, rel=1e-12)
    assert np.allclose(plan.torso, 0.6 * base.torso + 0.4 * fast.torso, rtol=1e-12)
    assert np.allclose(plan.points, base.points, rtol=0, atol=1e-12)  # the same angles in both anchors
    check_foot_model(plan, HumanBody.default())


def test_interpolation_refuses_anchors_that_do_not_fit():
    base = load_gait("normal")
    other = replace(base, phases=base.phases * 0.99)
    with pytest.raises(ValueError, match="different stride phases"):
        _interpolate([base, other], [0.5, 0.5], "normal")
    with pytest.raises(ValueError, match="different foot models"):
        _interpolate([base, replace(base, meta={"optimisation": {"foot_model": {"stiffness": 1.0}}})], [0.5, 0.5], "normal")


def test_gains_interpolate_linearly_and_refuse_different_switches():
    a = load_baseline_gains("normal")
    b = a.scaled(Similarity(1.2, 1.0))  # every torque gain × 1.2
    mid = interpolate_gains([a, b], [0.5, 0.5])
    assert mid.kp.hip == pytest.approx(1.1 * a.kp.hip) and mid.balance.torso_kd == pytest.approx(1.1 * a.balance.torso_kd)
    assert mid.feedforward_from == a.feedforward_from
    assert interpolate_gains([a], [1.0]) is a
    with pytest.raises(ValueError, match="feedforward_from"):
        interpolate_gains([a, replace(a, feedforward_from=a.feedforward_from + 1)], [0.5, 0.5])


def test_a_scaled_plan_fits_the_scaled_body_only():
    s = Similarity(1.2, 1.1)
    plan = load_gait("normal").scaled(s)
    body = HumanBody(s.config(HumanBody.default().config))
    check_foot_model(plan, body)
    with pytest.raises(ValueError, match="another foot model"):
        check_foot_model(plan, HumanBody.default())


def test_bad_family_files_are_refused(tmp_path):
    with pytest.raises(FileNotFoundError):
        GaitFamily.load("normal", tmp_path / "none.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ValueError, match="corrupt"):
        GaitFamily.load("normal", tmp_path / "bad.json")
    (tmp_path / "other.json").write_text(json.dumps({"format": "x"}))
    with pytest.raises(ValueError, match="not a bridgewalk-gait-family"):
        GaitFamily.load("normal", tmp_path / "other.json")
    with pytest.raises(ValueError, match="ascending"):
        GaitFamily("normal", [Anchor("normal", "normal", 2.0), Anchor("normal", "normal", 1.0)], 1.8, 9.81)

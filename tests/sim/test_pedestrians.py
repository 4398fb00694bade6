"""Pedestrians walking: dynamic similarity of the whole closed loop, the reference pedestrian
bit for bit, the family's pace at other sizes, and the refusals."""

import numpy as np
import pytest

from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.gait.family import GaitFamily
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.human import HumanBody
from bridgewalk_env.human.pedestrian import Pedestrian
from bridgewalk_env.human.similarity import Similarity
from bridgewalk_env.sim.man_bridge import ManBridgeSimulator
from bridgewalk_env.sim.pedestrian import pedestrian_walker, walked_pace
from bridgewalk_env.sim.simulator import DEFAULT_CTRL_DT, WalkSimulator
from bridgewalk_env.dynamics.body_sim import DEFAULT_DT

FOOTSTEPS = 12


def _reference_pace() -> float:
    """The shipped normal gait's walked pace, as the family records it."""
    return next(a.walked_pace for a in GaitFamily.load("normal").anchors if a.plan == "normal")


def _walk(sim, steps=FOOTSTEPS):
    out = sim.run(steps, record=True)
    assert out["steps_completed"] == steps and not out["fell"]
    return out, out["trajectory"]


def test_a_geometrically_scaled_walker_walks_the_scaled_gait_to_the_same_dimensionless_trajectory():
    """Alexander & Jayes 1983: lengths λ, times √λ, forces μ, torques μλ. Body, heel pad, plan,
    gains and time step all scaled; the trajectory in units of (H, √(H/g), m g) is the
    reference's to round-off (the contact's Newton tolerance; a loaded-point threshold of the
    feed-forward fixed in N instead of body weights made it 1.8e-5)."""
    s = Similarity(mass_ratio=1.3, length_ratio=1.1)
    ref_body = HumanBody.default()
    body = HumanBody(s.config(ref_body.config))
    plan, gains = load_gait("normal"), load_baseline_gains("normal")
    ref, tr = _walk(WalkSimulator(plan, ref_body, gains))
    out, tr2 = _walk(WalkSimulator(plan.scaled(s), body, gains.scaled(s), dt=DEFAULT_DT * s.time,
                                   ctrl_dt=DEFAULT_CTRL_DT * s.time))
    n = min(len(tr["q"]), len(tr2["q"]))
    q = tr2["q"][:n].copy()
    q[:, :2] /= s.length
    assert np.abs(q - tr["q"][:n]).max() < 1e-6
    assert np.abs(tr2["grf"][:n] / body.weight - tr["grf"][:n] / ref_body.weight).max() < 1e-6
    assert np.abs(tr2["u"][:n] / s.torque - tr["u"][:n]).max() < 1e-3  # N·m of the reference
    assert walked_pace(out) * s.time == pytest.approx(walked_pace(ref), rel=1e-9)
    assert out["step_length_mean"] / s.length == pytest.approx(ref["step_length_mean"], rel=1e-6)


def test_the_similarity_test_can_fail_unscaled_gains_walk_another_gait():
    s = Similarity(mass_ratio=1.3, length_ratio=1.1)
    ref_body = HumanBody.default()
    plan, gains = load_gait("normal"), load_baseline_gains("normal")
    _, tr = _walk(WalkSimulator(plan, ref_body, gains), 4)
    sim = WalkSimulator(plan.scaled(s), HumanBody(s.config(ref_body.config)), gains, dt=DEFAULT_DT * s.time,
                        ctrl_dt=DEFAULT_CTRL_DT * s.time)
    tr2 = sim.run(4, record=True)["trajectory"]
    n = min(len(tr["q"]), len(tr2["q"]))
    assert np.abs(tr2["q"][:n, 3:] - tr["q"][:n, 3:]).max() > 1e-3


def test_the_reference_pedestrian_walks_the_shipped_gait_bit_for_bit():
    _, shipped = _walk(WalkSimulator("normal"))
    for ped in ({}, {"mass": 75.0, "height": 1.80}):
        sim = WalkSimulator("normal", pedestrian=ped)
        out, tr = _walk(sim)
        for key in ("q", "qd", "u", "grf"):
            assert np.array_equal(tr[key], shipped[key]), key
    assert out["pedestrian"] == {"mass": 75.0, "height": 1.8, "pace": pytest.approx(_reference_pace(), abs=1e-4)}


@pytest.fixture(scope="module")
def reference_walk():
    out, _ = _walk(WalkSimulator("normal"), 30)
    return out


@pytest.mark.parametrize("mass, height", [(50.0, 1.55), (120.0, 1.95), (120.0, 1.50), (45.0, 2.00)])
def test_pedestrians_of_other_sizes_walk_at_the_familys_pace(mass, height, reference_walk):
    """At the reference's Froude pace a pedestrian walks the scaled shipped gait: on a physics
    step scaled by √λ too, exactly the asked pace and the scaled step; on the shared 1-ms step
    (walkers on one bridge share it) the walk moves with the step's size (the knee-band walker:
    107.6 /min at 1 ms, 111.3 at 0.5 ms; q9 106.9 / 107.1): measured 1.0 and 1.3 % under the
    asked pace and 1.2-1.6 % shorter steps at 1.55 and 1.50 m, within 0.5 % for the tall ones
    (q9: all within 0.5 %). The family promises ± 3 % (issue 16)."""
    ped = {"mass": mass, "height": height}
    sim = WalkSimulator("normal", pedestrian=ped)
    out, _ = _walk(sim, 30)
    pace = sim.pedestrian.pace
    assert walked_pace(out) == pytest.approx(pace, rel=0.02)
    assert sim.body.config.body_mass == mass
    # the step length scales with the height at equal Froude pace
    ref_step = reference_walk["step_length_mean"] / 1.80
    assert out["step_length_mean"] / height == pytest.approx(ref_step, rel=0.02)
    dt = DEFAULT_DT * np.sqrt(height / 1.80)
    similar, _ = _walk(WalkSimulator("normal", pedestrian=ped, dt=dt, ctrl_dt=DEFAULT_CTRL_DT * dt / DEFAULT_DT), 30)
    assert walked_pace(similar) == pytest.approx(pace, rel=1e-9)
    assert similar["step_length_mean"] / height == pytest.approx(ref_step, rel=1e-9)


def test_a_pedestrian_crosses_the_nominal_bridge():
    sim = ManBridgeSimulator("normal", compliance=1.0, pedestrian={"mass": 100.0, "height": 1.70})
    out = sim.run(int((sim.deck_end - sim.start_x) / sim.plan.step_length) + 4)
    assert not out["fell"] and sim.q[0] > sim.deck_end


def test_pedestrian_refusals():
    with pytest.raises(ValueError, match="no body or gains"):
        WalkSimulator("normal", body=HumanBody.default(), pedestrian={})
    with pytest.raises(ValueError, match="no body or gains"):
        WalkSimulator(load_gait("normal"), pedestrian={})
    with pytest.raises(ValueError, match=r"pedestrian.pace 2\.38 Hz at height 2 m is outside the normal gait family"):
        WalkSimulator("normal", pedestrian={"pace": 2.38, "height": 2.0})
    with pytest.raises(ValueError, match="pedestrian.height"):
        pedestrian_walker({"height": 2.2})


def test_pedestrian_walker_fills_in_the_pace_and_scales_the_gains():
    ped, body, plan, gains = pedestrian_walker(Pedestrian(mass=60.0, height=1.6), "normal")
    s = Similarity(60.0 / 75.0, 1.6 / 1.8)
    ref = load_baseline_gains("normal")
    assert ped.pace == pytest.approx(_reference_pace() * np.sqrt(1.8 / 1.6))
    assert gains.kp.knee == pytest.approx(ref.kp.knee * s.torque)
    assert gains.kd.hip == pytest.approx(ref.kd.hip * s.rotational_damping)
    assert gains.balance.swing_velocity_gain == pytest.approx(ref.balance.swing_velocity_gain / s.velocity)
    assert gains.balance.double_support_lead == ref.balance.double_support_lead
    assert plan.step_time == pytest.approx(0.55 * s.time) and plan.step_length == pytest.approx(0.55 * s.length)
    assert gains.scaled(Similarity()) is gains and plan.scaled(Similarity()) is plan


def test_a_footstep_of_no_whole_number_of_substeps_gets_a_table_of_stride_phases():
    from bridgewalk_env.sim.simulator import feedforward_table

    plan, body = load_gait("normal").scaled(Similarity(1.0, 1.0), 1.05), HumanBody.default()  # T = 0.5238 s
    n = round(plan.step_time / DEFAULT_DT)
    table = feedforward_table(plan, body, DEFAULT_DT, 3, "load")
    assert table.shape == (2 * n, 5)
    exact = feedforward_table(plan, body, plan.step_time / n, 3, "load")  # T / n exactly
    assert np.array_equal(table, exact)

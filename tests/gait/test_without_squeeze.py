"""The feed-forward without the feet's double-support squeeze (gait.inverse_dynamics.without_squeeze)."""

import dataclasses

import numpy as np
import pytest

from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.gait.inverse_dynamics import LOADED_POINT, inverse_dynamics, simulate_plan, without_squeeze
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.human import HumanBody
from bridgewalk_env.human.body import CONTACT_POINTS
from bridgewalk_env.sim.simulator import WalkSimulator, feedforward_table

DT = 1e-3


@pytest.fixture(scope="module")
def run():
    body, plan = HumanBody.default(), load_gait("normal")
    sim = simulate_plan(plan, body, 4.0, DT)
    q, grf, u = sim["q"][:-1], sim["grf"], sim["u"]
    u2, f2 = without_squeeze(body, q, grf, u)
    loaded = grf[:, :, 1] > LOADED_POINT  # the default body: 1 N
    both = (loaded[:, 0] | loaded[:, 1]) & (loaded[:, 2] | loaded[:, 3])
    return body, plan, sim, u2, f2, both


def test_single_support_is_left_as_it_is(run):
    _, _, sim, u2, f2, both = run
    assert 0.1 < both.mean() < 0.3  # the plan's double support, about a fifth of the stride
    assert np.array_equal(u2[~both], sim["u"][~both]) and np.array_equal(f2[~both], sim["grf"][~both])


def test_the_feet_no_longer_push_against_each_other(run):
    _, _, sim, _, f2, both = run
    grf, new = sim["grf"][both], f2[both]
    loaded = grf[:, :, 1] > LOADED_POINT  # the default body: 1 N
    np.testing.assert_allclose(new.sum(1), grf.sum(1), rtol=0, atol=1e-8)  # the total force kept
    assert np.array_equal(new[~loaded], grf[~loaded])  # unloaded points untouched
    # the vertical forces hardly move (only the moment's small correction) and never pull
    assert np.abs(new[:, :, 1] - grf[:, :, 1]).max() < 0.02 * 735.75 and (new[loaded][:, 1] > 0).all()
    # every loaded point's force along the resultant, to within that correction
    ratio = grf[:, :, 0].sum(1) / np.where(loaded, grf[:, :, 1], 0).sum(1)
    assert np.abs(new[:, :, 0] - np.where(loaded, new[:, :, 1], 0) * ratio[:, None]).max() < 0.02 * 735.75
    feet_old = grf[:, :, 0].reshape(-1, 2, 2).sum(2)
    feet_new = new[:, :, 0].reshape(-1, 2, 2).sum(2)
    assert (feet_old[:, 0] * feet_old[:, 1] < 0).mean() > 0.3  # the pads' squeeze: opposite pushes
    assert not (feet_new[:, 0] * feet_new[:, 1] < -1e-9).any()


def test_the_torques_are_the_inverse_dynamics_of_the_new_forces(run):
    """An independent formulation: HumanBody's inverse dynamics (eq. 10 from the mass matrix)
    with the old and the new point forces differs by the returned torque change, and the
    torso's accelerations hardly move (the moment of the re-shared forces about the body is
    that of Δf_x over the points' few-mm height spread)."""
    body, plan, sim, u2, f2, both = run
    q, qd, grf = sim["q"], sim["qd"], sim["grf"]
    idx = np.flatnonzero(both)[:: max(1, both.sum() // 12)]
    for i in idx:
        psidd = np.zeros(6)  # any joint accelerations: the difference is linear in the forces
        old = [(seg, body.tree.contact_local[c], grf[i, c]) for c, (_, seg, _) in enumerate(CONTACT_POINTS)]
        new = [(seg, body.tree.contact_local[c], f2[i, c]) for c, (_, seg, _) in enumerate(CONTACT_POINTS)]
        a_old, u_old = inverse_dynamics(body, q[i], qd[i], psidd, old)
        a_new, u_new = inverse_dynamics(body, q[i], qd[i], psidd, new)
        np.testing.assert_allclose(a_new, a_old, rtol=0, atol=1e-9)  # the torso moves as before
        # with the torso held to the old accelerations the torque change is exactly -J_ψᵀ Δf
        np.testing.assert_allclose(u2[i] - sim["u"][i], u_new - u_old, rtol=0, atol=1e-6)


def test_the_table_option_and_the_closed_loop():
    body, plan = HumanBody.default(), load_gait("normal")
    gains = load_baseline_gains("normal")
    pads = feedforward_table(plan, body, DT, gains.feedforward_from)
    load = feedforward_table(plan, body, DT, gains.feedforward_from, "load")
    assert np.array_equal(pads[:, 3:], load[:, 3:])  # the torso reference is the same run's
    jump = lambda t: np.abs(np.diff(t[:, 0])).max()  # the hip's largest change per ms
    assert jump(load) < jump(pads) / 3
    sim = WalkSimulator("normal", gains=dataclasses.replace(gains, feedforward_double_support="load"))
    sim.reset()
    assert sim.run(30)["steps_completed"] >= 30
    with pytest.raises(ValueError, match="feedforward_double_support"):
        dataclasses.replace(gains, feedforward_double_support="legs")
    with pytest.raises(ValueError, match="double_support"):
        feedforward_table(plan, body, DT, 1, "legs")


def test_a_similar_walker_gets_the_similar_table():
    """The loaded-point threshold scales with the body weight (1 N on the 75-kg reference): a
    walker 1.3x heavier and 1.1x taller gets the reference's feed-forward table scaled by
    m g L to round-off. The knee-band candidate plan (tools/walker_load/knee_b2.json) has toe
    loads of 0.8-1 N in double support, where a fixed 1 N threshold made the tables differ by
    0.14 N m (of the reference's)."""
    from pathlib import Path

    from bridgewalk_env.human.similarity import Similarity

    s = Similarity(mass_ratio=1.3, length_ratio=1.1)
    ref = HumanBody.default()
    body = HumanBody(s.config(ref.config))
    plan = load_gait(Path(__file__).resolve().parents[2] / "tools" / "walker_load" / "knee_b2.json")
    table = feedforward_table(plan, ref, DT, 3, "load")
    scaled = feedforward_table(plan.scaled(s), body, DT * s.time, 3, "load")
    assert np.abs(scaled[:, :3] / s.torque - table[:, :3]).max() < 1e-8  # N m of the reference

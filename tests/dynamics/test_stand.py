"""Quiet standing (control/stand.py): the posture is a static equilibrium, and the body holds it.

The equilibrium is checked with the independent formulation (the mixed Lagrange equations
on the physical coordinates, eq. 3), the holding in the compiled simulator with the static
torques in step E (``u_held``); the same torques as eq. 13's feed-forward in step D let a
loaded foot creep, which is why ``u_held`` exists.
"""

from __future__ import annotations

import numpy as np
import pytest

from bridgewalk_env.control.stand import standing_posture
from bridgewalk_env.dynamics.body_sim import STAND_KD, STAND_KP, BodySimulator
from bridgewalk_env.human.body import HumanBody
from bridgewalk_env.human.pedestrian import Pedestrian


def _contact_forces(body, posture):
    t = body.tree
    return [(seg, local, (0.0, posture.point_load))
            for seg, local in zip(("foot_r", "foot_r", "foot_l", "foot_l"), t.contact_local)]


@pytest.mark.parametrize("mass, height", [(75.0, 1.80), (50.0, 1.55), (120.0, 1.95), (45.0, 2.00)])
def test_posture_is_a_static_equilibrium(mass, height):
    body = HumanBody.default() if (mass, height) == (75.0, 1.80) else Pedestrian(mass, height, None).body()
    p = standing_posture(body)
    # each contact point carries a quarter of the weight on a flat foot, sunk by load / k
    pos, _ = body.contact_point_states(p.q, np.zeros(9))
    assert p.point_load == pytest.approx(body.weight / 4, rel=1e-12)
    np.testing.assert_allclose(pos[:, 1], -p.point_load / body.tree.k, atol=1e-12)
    # the COM over the centroid of the contact points, a few cm in front of the ankles
    assert body.center_of_mass(p.q)[0][0] == pytest.approx(pos[:, 0].mean(), abs=1e-10)
    assert 0.02 < p.com_ahead_of_ankle < 0.07
    assert p.q[3] == p.q[4] == p.q[6] == p.q[7] == 0.0  # hips and knees straight
    # the joint torques balance gravity and the point loads: q̈ = 0 in the DAE formulation
    qdd = body.accelerations_dae(p.q, np.zeros(9), p.u_ff, _contact_forces(body, p))
    assert np.abs(qdd).max() < 1e-9


def _stand(body, posture, seconds, q0=None, qd0=None, feedforward_in_d=False):
    sim = BodySimulator(body)
    sim.reset(posture.q if q0 is None else q0, qd0)
    law = dict(psi_ref=posture.q[3:], kp=np.full(6, STAND_KP), kd=np.full(6, STAND_KD))
    law.update({"u_ff": posture.u_ff} if feedforward_in_d else {"u_held": posture.u_ff})
    heel0 = body.contact_point_states(sim.q, sim.qd)[0][0, 0]
    tr = sim.record(seconds, **law)
    heel = body.contact_point_states(sim.q, sim.qd)[0][0, 0]
    return tr, heel - heel0


def test_standing_holds_the_posture_still():
    body = HumanBody.default()
    p = standing_posture(body)
    tr, creep = _stand(body, p, 5.0)
    assert not str(tr["fall_reason"])
    assert abs(creep) < 1e-6  # m over 5 s
    assert np.abs(tr["q"][-1] - p.q).max() < 1e-6
    # the feet carry the weight, shared equally by heel and toe
    np.testing.assert_allclose(tr["grf"][-1, :, 1], body.weight / 2, rtol=1e-6)


def test_feedforward_in_step_d_creeps():
    """The documented reason for ``u_held``: the same torques in D, gravity in E, let the
    unpowered linkage sag inside every E step and the loaded feet creep (≈ a h / 2)."""
    body = HumanBody.default()
    p = standing_posture(body)
    _, creep = _stand(body, p, 1.0, feedforward_in_d=True)
    assert abs(creep) > 5e-3  # m in 1 s


def test_perturbed_starts_stand():
    """Joint PD around the posture, no balance law: every perturbed start (±2 deg per joint,
    ±0.05 m/s) stands 5 s; over 10 s two of the 20 creep on eq. 6's viscous friction (below
    v0 = 0.01 m/s a loaded foot slides at F v0 / (mu N)) and fall near t = 8 s. With v0 =
    1e-4 all 20 settle within 1.3 deg of the posture, so the open item is the friction law or
    a COM-feedback balance law, not the posture."""
    body = HumanBody.default()
    p = standing_posture(body)
    stood = []
    for seed in range(20):
        rng = np.random.default_rng(seed)
        q0, qd0 = p.q.copy(), np.zeros(9)
        q0[3:] += np.radians(rng.uniform(-2.0, 2.0, 6))
        qd0[:2] += rng.uniform(-0.05, 0.05, 2)
        tr, _ = _stand(body, p, 10.0, q0, qd0)
        fell = str(tr["fall_reason"])
        assert not fell or tr["t"][-1] > 5.0, seed
        stood.append(not fell)
    assert sum(stood) >= 18


def test_posture_refuses_a_foot_it_cannot_stand_on():
    body = HumanBody.default()
    bad = body.tree._replace(contact_local=body.tree.contact_local + np.array([-1.0, 0.0]))  # points 1 m behind
    body.tree = bad
    with pytest.raises(ValueError, match="centre of mass over the feet"):
        standing_posture(body)

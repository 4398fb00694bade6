"""The fixed-step integrator (D implicit + E RK4) of bridgewalk_env.dynamics.integrator."""

import numpy as np
import pytest

from bridgewalk_env.dynamics.body_sim import DEFAULT_DT, BodySimulator

# Hold the standing pose. Three PD joints in series must be stiffer than the toppling
# stiffness m g h ≈ 736 N m/rad of the whole body: 2 x 2000 per joint level in series is.
STAND_KP = np.full(6, 2000.0)  # N m/rad
STAND_KD = np.full(6, 100.0)  # N m s/rad


def flying_state(body, rng):
    q = body.standing_q()
    q[1] = 200.0  # 5 s of free fall stays well above the ground
    q[2:] = rng.uniform(-0.6, 0.6, 7)
    return q, rng.normal(size=9) * 2.0


def test_passive_chain_conserves_energy(body, rng):
    """No contact, no torques: relative energy drift < 1e-5 over 5 s at the default step."""
    for gravity in (0.0, body.gravity):
        sim = BodySimulator(body, gravity=gravity)
        q, qd = flying_state(body, rng)
        sim.reset(q, qd)
        kinetic0 = 0.5 * qd @ body.mass_matrix(q) @ qd
        e0 = sim.energy()
        sim.run(int(round(5.0 / DEFAULT_DT)))
        assert sim.t == pytest.approx(5.0)
        assert abs(sim.energy() - e0) / kinetic0 < 1e-5


def test_passive_chain_converges_at_fourth_order(body, rng):
    q, qd = flying_state(body, rng)
    T = 0.4

    def final(dt):
        sim = BodySimulator(body, dt=dt, gravity=0.0)
        sim.reset(q, qd)
        sim.run(int(round(T / dt)))
        return sim.q

    ref = final(0.25e-3)
    errors = [np.abs(final(dt) - ref).max() for dt in (8e-3, 4e-3, 2e-3)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.7), orders


def test_standing_settles_to_body_weight(paper_body):
    """Held upright by PD on rigid ground: total vertical contact force = weight within 0.1 %."""
    body = paper_body
    sim = BodySimulator(body)
    sim.reset(body.standing_q(penetration=0.002))
    sim.run(4000, kp=STAND_KP, kd=STAND_KD)  # settle
    sim.run(1000, kp=STAND_KP, kd=STAND_KD)  # average over the last second
    assert sim.grf[:, 1].sum() == pytest.approx(body.weight, rel=1e-3)


def hunt_crossley_body(body):
    """The body on heel pads with Hunt–Crossley damping only (b = 0, c = 0.85 s/m: gait2d)."""
    import dataclasses

    from bridgewalk_env.human import HumanBody

    contact = dataclasses.replace(body.config.contact, damping=0.0, hunt_crossley=0.85)
    return HumanBody(dataclasses.replace(body.config, contact=contact))


@pytest.mark.parametrize("law", ["paper", "hunt_crossley"])
def test_contact_impulse_equals_momentum_change(body, law):
    """The reported contact forces are what the body received: ∫ΣF dt = m Δv_COM + W Δt ŷ."""
    body = hunt_crossley_body(body) if law == "hunt_crossley" else body
    sim = BodySimulator(body)
    q = body.standing_q(penetration=-0.01)  # dropped from 1 cm
    q[3], q[6] = 0.2, -0.2  # feet apart: the landing rocks and slides a little
    sim.reset(q, np.r_[0.3, 0.0, 0.2, np.zeros(6)])
    for _ in range(5):
        v0 = body.center_of_mass(sim.q, sim.qd)[1]
        sim.run(100, kp=STAND_KP, kd=STAND_KD)
        v1 = body.center_of_mass(sim.q, sim.qd)[1]
        impulse = sim.grf.sum(axis=0) * 0.1
        # D conserves momentum exactly (positions frozen); RK4 to its truncation error
        np.testing.assert_allclose(impulse, body.total_mass * (v1 - v0) + [0.0, body.weight * 0.1],
                                   rtol=1e-4)


def test_hunt_crossley_landing_has_no_force_jump(paper_body):
    """Dropped from 1 cm: on the paper's law the first loaded substep already carries b·v of
    damping force; on the Hunt–Crossley law (b = 0) the force starts from ≈ 0 and rises
    with the penetration. Both settle to body weight."""
    body = paper_body
    first = {}
    for law, b in (("paper", body), ("hunt_crossley", hunt_crossley_body(body))):
        sim = BodySimulator(b)
        sim.reset(b.standing_q(penetration=-0.01))
        forces = []
        for _ in range(200):
            sim.run(1, kp=STAND_KP, kd=STAND_KD)
            forces.append(sim.grf[:, 1].sum())
        k = next(i for i, f in enumerate(forces) if f > 0.0)  # touches within this substep (spring of E only)
        first[law] = forces[k + 1]  # the first whole substep in contact
        sim.run(4000, kp=STAND_KP, kd=STAND_KD)
        sim.run(1000, kp=STAND_KP, kd=STAND_KD)  # the mean over the last second
        assert sim.grf[:, 1].sum() == pytest.approx(b.weight, rel=1e-3)
    v = np.sqrt(2 * 9.81 * 0.01)  # landing speed, m/s
    b4 = 4 * body.config.contact.damping  # four points land at once
    m = body.total_mass
    # implicit damper on the whole body: F = b v / (1 + b h / m)
    assert first["paper"] == pytest.approx(b4 * v / (1 + b4 * DEFAULT_DT / m), rel=0.1)
    assert first["hunt_crossley"] < 0.1 * first["paper"]


def test_only_relative_motion_matters(body):
    """Standing on a surface that slides at constant speed (and sits higher) is standing."""
    speed, height = 0.7, 0.25
    rigid = BodySimulator(body)
    moving = BodySimulator(body, surface_height=height, surface_speed=speed)
    q0 = body.standing_q(penetration=0.002)
    q1 = q0 + np.r_[0.0, height, np.zeros(7)]
    qd1 = np.r_[speed, np.zeros(8)]
    rigid.reset(q0)
    moving.reset(q1, qd1)
    for _ in range(3):
        rigid.run(500, kp=STAND_KP, kd=STAND_KD)
        moving.run(500, kp=STAND_KP, kd=STAND_KD)
        np.testing.assert_allclose(moving.q - np.r_[speed * moving.t, height, np.zeros(7)], rigid.q, atol=1e-9)
        np.testing.assert_allclose(moving.grf, rigid.grf, atol=1e-6)


def test_sliding_feet_feel_coulomb_friction(body):
    """Feet sliding faster than v0: each point's friction is −μ R_y (eq. 5), against the slip."""
    sim = BodySimulator(body)
    q0 = body.standing_q(penetration=body.weight / (4 * body.config.contact.stiffness))
    sim.reset(q0, np.r_[0.5, np.zeros(8)])
    mu = body.config.contact.friction
    for _ in range(3):
        sim.run(1, kp=STAND_KP, kd=STAND_KD)
        _, vel = body.contact_point_states(sim.q, sim.qd)
        assert np.all(vel[:, 0] > body.config.contact.slip_velocity)  # still sliding forward
        assert np.all(sim.grf[:, 1] > 50.0)
        np.testing.assert_allclose(sim.grf[:, 0], -mu * sim.grf[:, 1], rtol=0.02)


def test_divergence_is_reported_not_propagated(body):
    sim = BodySimulator(body, dt=0.05)  # far beyond the contact spring's stability limit
    sim.reset(body.standing_q(penetration=0.05))
    with pytest.raises(FloatingPointError, match="body simulation failed"):
        for _ in range(200):
            sim.run(10, kp=STAND_KP, kd=STAND_KD)
    assert np.all(np.isfinite(sim.q)) and np.all(np.isfinite(sim.qd))


def test_bad_arguments(body):
    with pytest.raises(ValueError, match="dt"):
        BodySimulator(body, dt=0.0)
    sim = BodySimulator(body)
    with pytest.raises(ValueError, match="kd must be >= 0"):
        sim.run(1, kd=-np.ones(6))
    with pytest.raises(ValueError, match="n must be a non-negative integer"):
        sim.run(2.5)
    with pytest.raises(ValueError, match=r"kp must have shape \(6,\)"):
        sim.run(1, kp=np.ones(5))

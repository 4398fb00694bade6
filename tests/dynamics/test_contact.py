"""The contact law of eqs. 4-6."""

import numpy as np
import pytest

from bridgewalk_env.dynamics.contact import (
    clipped_linear,
    clipped_linear_potential,
    contact_force,
    contact_forces,
)
from bridgewalk_env.human.anthropometry import ContactParameters

K, B, MU, V0 = 1e5, 1e3, 1.0, 0.01


def law(y, yd, xd):
    return np.array(contact_force(y, yd, xd, K, B, MU, V0))


def test_no_force_above_the_surface():
    for y in (0.0, 1e-9, 0.1):
        np.testing.assert_array_equal(law(y, -1.0, 0.5), [0.0, 0.0])


def test_spring_damper_while_penetrating():
    assert law(-0.002, 0.0, 0.0)[1] == pytest.approx(200.0)
    assert law(-0.002, -0.1, 0.0)[1] == pytest.approx(200.0 + 100.0)  # approaching: more force
    assert law(-0.002, 0.1, 0.0)[1] == pytest.approx(200.0 - 100.0)


def test_never_pulls():
    rng = np.random.default_rng(0)
    f = contact_forces(rng.uniform(-0.01, 0.01, 2000), rng.uniform(-3, 3, 2000), rng.uniform(-1, 1, 2000),
                       ContactParameters(K, B, MU, V0))
    assert f[:, 1].min() >= 0.0
    assert law(-0.001, 5.0, 0.0)[1] == 0.0  # separating fast: the damper would pull, clamped
    hc = contact_forces(rng.uniform(-0.01, 0.01, 2000), rng.uniform(-3, 3, 2000), rng.uniform(-1, 1, 2000),
                        ContactParameters(K, 0.0, MU, V0, hunt_crossley=0.85))
    assert hc[:, 1].min() >= 0.0


def test_hunt_crossley_damping_grows_with_penetration_and_starts_at_zero():
    """R_y = k d (1 − c ẏ) − b ẏ (Hunt & Crossley 1975) below the no-pull clamp."""
    c = 0.85
    for d, yd in ((0.002, -0.1), (0.01, -0.3), (0.005, 0.2)):
        ry = contact_force(-d, yd, 0.0, K, B, MU, V0, c)[1]
        assert ry == pytest.approx(K * d * (1.0 - c * yd) - B * yd)
    # with b = 0 a landing point feels no jump: the force -> 0 as the penetration -> 0 at any speed
    assert contact_force(-1e-9, -2.0, 0.0, K, 0.0, MU, V0, c)[1] == pytest.approx(K * 1e-9 * (1 + 2 * c))
    assert contact_force(-1e-9, -2.0, 0.0, K, B, MU, V0, 0.0)[1] == pytest.approx(2.0 * B, rel=1e-6)  # eq. 4: a jump
    # it never pulls: separating faster than 1/c the force is clamped at 0
    assert contact_force(-0.004, 1.0 / c + 0.5, 0.0, K, 0.0, MU, V0, c)[1] == 0.0


def test_contact_parameters_refuse_a_bad_hunt_crossley_coefficient():
    for bad in (-0.1, 11.0, float("nan")):
        with pytest.raises(ValueError, match="contact.hunt_crossley"):
            ContactParameters(K, B, MU, V0, hunt_crossley=bad)


def test_coulomb_friction_opposes_slip():
    n = law(-0.003, 0.0, 0.0)[1]
    assert law(-0.003, 0.0, 0.5)[0] == pytest.approx(-MU * n)
    assert law(-0.003, 0.0, -0.5)[0] == pytest.approx(MU * n)
    for xd in np.linspace(-0.2, 0.2, 41):
        assert law(-0.003, 0.0, xd)[0] * xd <= 0.0


def test_linear_zone_and_continuity():
    """Eq. 6 with g = 1/v0 below v0; continuous at zero slip and at ±v0."""
    n = law(-0.003, 0.0, 0.0)[1]
    assert law(-0.003, 0.0, 0.4 * V0)[0] == pytest.approx(-(1 / V0) * MU * n * 0.4 * V0)
    assert law(-0.003, 0.0, 0.0)[0] == 0.0
    for edge in (V0, -V0):
        below, above = law(-0.003, 0.0, edge * (1 - 1e-9))[0], law(-0.003, 0.0, edge * (1 + 1e-9))[0]
        assert below == pytest.approx(above, rel=1e-6)
    xs = np.linspace(-3 * V0, 3 * V0, 601)
    fx = np.array([law(-0.003, 0.0, x)[0] for x in xs])
    assert np.max(np.abs(np.diff(fx))) <= MU * n / V0 * (xs[1] - xs[0]) * (1 + 1e-9)  # Lipschitz: no jump


def test_clipped_linear_potential_is_its_antiderivative():
    rng = np.random.default_rng(1)
    for _ in range(50):
        c, d = rng.normal() * 5, abs(rng.normal()) * 3
        lo = -abs(rng.normal()) * 4
        hi = abs(rng.normal()) * 4 if rng.random() < 0.8 else np.inf
        s = rng.normal() * 5
        eps = 1e-6
        dP = (clipped_linear_potential(c, d, lo, hi, s + eps) - clipped_linear_potential(c, d, lo, hi, s - eps)) / (2 * eps)
        assert -dP == pytest.approx(clipped_linear(c, d, lo, hi, s)[0], abs=1e-5)
        for edge in ((c - hi) / d if d else 0.0, (c - lo) / d if d else 0.0):  # continuous at the kinks
            if np.isfinite(edge):
                below = clipped_linear_potential(c, d, lo, hi, edge - 1e-9)
                above = clipped_linear_potential(c, d, lo, hi, edge + 1e-9)
                assert below == pytest.approx(above, abs=1e-6)

"""Stability measures against closed forms and independent computations.

- Hof's margin: the linear inverted pendulum (LIP) x = A e^{ω0 t} + B e^{−ω0 t}, whose
  XcoM = 2 A e^{ω0 t} is the divergent component; the pendulum integrated with its pivot
  at the boundary returns iff b > 0; on a simulated walk, the strike count against the
  simulator's own and the COM velocity against a difference quotient of the COM position.
- Floquet: linear maps with known eigenvalues, a nonlinear map with a known
  linearisation, the baseline's stride map checked by the decay of a perturbation.
- Searches: stub success rates with known thresholds.
"""

import math

import numpy as np
import pytest

from bridgewalk_env.analysis.critical import find_critical_compliance, success_rate_search
from bridgewalk_env.analysis.floquet import (decay_rate, fixed_point, floquet_multipliers, perturbation_decay,
                                             step_jacobian)
from bridgewalk_env.analysis.hof import com_trajectory, extrapolated_com, margin_of_stability, margins_at_heel_strikes
from bridgewalk_env.dynamics.events import detect_heel_strikes
from bridgewalk_env.experiments.floquet import baseline_floquet
from bridgewalk_env.sim.stride_map import BaselineStepMap

G, L = 9.81, 0.95
W0 = math.sqrt(G / L)


# ----------------------------------------------------------------------------- Hof margin
def test_xcom_is_the_divergent_component_of_the_lip():
    t = np.linspace(0.0, 1.0, 11)
    for A, B in ((0.0, 0.3), (0.02, -0.1), (-0.01, 0.05)):
        x = A * np.exp(W0 * t) + B * np.exp(-W0 * t)
        v = W0 * (A * np.exp(W0 * t) - B * np.exp(-W0 * t))
        np.testing.assert_allclose(extrapolated_com(x, v, L, G), 2.0 * A * np.exp(W0 * t), atol=1e-14)
        bos = 0.1 + 0.05 * t
        np.testing.assert_allclose(margin_of_stability(x, v, bos, L, G), bos - 2.0 * A * np.exp(W0 * t), atol=1e-14)
    # only the convergent component: XcoM constant (0) although x and v change
    x = 0.3 * np.exp(-W0 * t)
    assert np.ptp(x) > 0.2
    np.testing.assert_allclose(extrapolated_com(x, -W0 * x, L, G), 0.0, atol=1e-15)


@pytest.mark.parametrize("b", [0.02, -0.02])
def test_positive_margin_means_the_pendulum_over_the_toe_returns(b):
    # LIP with its pivot at the boundary u: x'' = ω0² (x − u); the COM starts 0.1 m behind
    # u, with the velocity that puts XcoM at u − b. It comes back iff b > 0.
    u, x0 = 0.5, 0.4
    v0 = (u - b - x0) * W0
    assert math.isclose(margin_of_stability(x0, v0, u, L, G), b, abs_tol=1e-14)
    x, v, h = x0, v0, 1e-4
    for _ in range(30000):  # 3 s, symplectic Euler
        v += h * W0 ** 2 * (x - u)
        x += h * v
        if x > u or v < 0:
            break
    assert (x > u) == (b < 0) and (v < 0) == (b > 0)


def test_margin_input_checks():
    with pytest.raises(ValueError, match="leg_length"):
        margin_of_stability(0.0, 1.0, 0.1, 0.0)
    with pytest.raises(ValueError, match="g must"):
        extrapolated_com(0.0, 1.0, 1.0, g=-9.81)


def test_heel_strike_rule_on_a_synthetic_force():
    t = np.arange(1, 201) * 0.01
    grf = np.zeros((200, 2, 2))
    grf[:, 1, 1] = 500.0  # left always loaded: no strike (it never swings)
    grf[:50, 0, 1] = 500.0
    grf[80:, 0, 1] = 500.0  # right unloaded 0.3 s, lands at sample 80
    grf[120:125, 0, 1] = 0.0  # a 50 ms unloading: a bounce, not a swing
    idx, foot = detect_heel_strikes(t, grf, 700.0)
    assert idx.tolist() == [80] and foot.tolist() == [0]
    idx, _ = detect_heel_strikes(t, grf, 700.0, min_swing_time=0.04)
    assert idx.tolist() == [80, 125]


@pytest.fixture(scope="module")
def walk():
    from bridgewalk_env.sim.simulator import WalkSimulator

    sim = WalkSimulator("normal", ctrl_dt=0.002)
    out = sim.run(12, record=True)
    return sim, out


def test_margins_on_a_baseline_walk(walk):
    sim, out = walk
    tr = out["trajectory"]
    m = margins_at_heel_strikes(sim.body, tr["t"], tr["q"], tr["qd"], tr["grf"])
    assert abs(len(m.t) - out["heel_strikes"]) <= 1
    np.testing.assert_allclose(m.t, sim.events.t[:len(m.t)], atol=0.0021)
    assert np.all(np.isfinite(m.margin))
    assert m.leg_length == pytest.approx(sim.body.config.leg_length)
    # normal gait: the feet alternate, and the landed foot's toe is ahead of the other's
    assert np.all(np.diff(m.foot) != 0)
    pos = np.array([sim.body.contact_point_states(tr["q"][i], tr["qd"][i])[0] for i in m.index])
    np.testing.assert_allclose(m.toe_x, pos[np.arange(len(m.t)), 2 * m.foot + 1, 0], atol=1e-12)
    other = np.where(m.foot == 0, pos[:, 3, 0], pos[:, 1, 0])
    assert np.all(m.toe_x > other)
    s = m.summary()
    assert s["n"] == len(m.t) and s["min"] <= s["mean"] and s["min"] == m.margin.min()


def test_com_velocity_matches_the_com_position_difference_quotient(walk):
    sim, out = walk
    tr = out["trajectory"]
    pos, vel = com_trajectory(sim.body, tr["q"], tr["qd"])
    fd = np.gradient(pos, tr["t"], axis=0)
    err = np.sqrt(np.mean((fd[1:-1] - vel[1:-1]) ** 2, axis=0))
    # m/s at 2 ms sampling: central differences err by h²/6 times the third derivative,
    # largest at the heel-strike impacts and mostly in y; x is what the margin uses
    assert err[0] < 2e-3 and err[1] < 5e-3
    # and it is not the torso's velocity (which the test would also accept if it were)
    assert np.sqrt(np.mean((tr["qd"][:, 0] - vel[:, 0]) ** 2)) > 10 * err[0]
    m = margins_at_heel_strikes(sim.body, tr["t"], tr["q"], tr["qd"], tr["grf"])
    np.testing.assert_allclose(m.com_vx, vel[m.index, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(m.xcom, pos[m.index, 0] + vel[m.index, 0] / m.omega0, atol=1e-12)


# ------------------------------------------------------------------------------- Floquet
def test_linear_map_eigenvalues_recovered():
    rng = np.random.default_rng(3)
    lam = np.array([0.9, -0.5, 0.2, 0.05])
    V = rng.normal(size=(4, 4))
    A = V @ np.diag(lam) @ np.linalg.inv(V)
    x_star = rng.normal(size=4)
    for central in (True, False):
        mu = floquet_multipliers(lambda x: x_star + A @ (x - x_star), x_star, eps=1e-4, central=central)
        np.testing.assert_allclose(mu, lam, atol=1e-6)  # sorted by modulus, descending
    # complex pair and per-coordinate scaling
    c, s = 0.8 * math.cos(0.7), 0.8 * math.sin(0.7)
    R = np.array([[c, -s * 1e3], [s / 1e3, c]])  # coordinates of very different size
    mu = floquet_multipliers(lambda x: R @ x, np.zeros(2), eps=1e-5, scale=[1e3, 1.0])
    np.testing.assert_allclose(np.sort_complex(mu), np.sort_complex([c + 1j * s, c - 1j * s]), atol=1e-6)


def test_nonlinear_map_with_known_linearisation():
    # P(x) = (0.5 x0 + x1², 0.3 x1 + sin(x0) x1 + 0.1 x0³) has the fixed point 0 and
    # the Jacobian [[0.5, 0], [0, 0.3]] there
    def P(x):
        return np.array([0.5 * x[0] + x[1] ** 2, 0.3 * x[1] + math.sin(x[0]) * x[1] + 0.1 * x[0] ** 3])

    J = step_jacobian(P, np.zeros(2), eps=1e-5)
    np.testing.assert_allclose(J, [[0.5, 0.0], [0.0, 0.3]], atol=1e-8)
    fp = fixed_point(P, [0.2, -0.1], max_iter=200, tol=1e-12)
    assert fp.converged and np.abs(fp.x).max() < 1e-11
    mu = floquet_multipliers(P, fp.x, eps=1e-6)
    np.testing.assert_allclose(np.abs(mu), [0.5, 0.3], atol=1e-6)
    d = perturbation_decay(P, np.zeros(2), [1e-3, 1e-3], 20)
    assert decay_rate(d, skip=5) == pytest.approx(0.5, abs=1e-3)


def test_fixed_point_chord_newton_and_period_two():
    A = np.array([[1.5, 0.2], [0.0, 0.4]])  # unstable: plain iteration diverges
    b = np.array([1.0, -2.0])
    x_true = np.linalg.solve(np.eye(2) - A, b)
    fp = fixed_point(lambda x: A @ x + b, [0.0, 0.0], max_iter=20, tol=1e-12, jacobian=A)
    assert fp.converged and np.allclose(fp.x, x_true, atol=1e-10)
    cyc = fixed_point(lambda x: -x, [1.0], max_iter=5, tol=1e-12, max_period=2)
    assert cyc.converged and cyc.period == 2
    assert not fixed_point(lambda x: -x, [1.0], max_iter=5, tol=1e-12).converged


def test_floquet_input_checks():
    with pytest.raises(ValueError, match="eps"):
        floquet_multipliers(lambda x: x, np.zeros(2), eps=0.0)
    with pytest.raises(ValueError, match="scale"):
        floquet_multipliers(lambda x: x, np.zeros(2), scale=[1.0])
    with pytest.raises(ValueError, match="x_star"):
        floquet_multipliers(lambda x: x, [np.nan])


@pytest.fixture(scope="module")
def step_map():
    m = BaselineStepMap("normal")
    m.reference_from_walk(8)
    return m


@pytest.mark.parametrize("gait", ["normal",  # q9 + tune_q8_split1: contracts at ~0.44 per stride
    pytest.param("legs-together", marks=pytest.mark.xfail(strict=True, reason=(
        "open: for the heel-pad legs-together baseline the iteration settles at |P(x) - x| = 0.2755 from "
        "the walked state (0.247 -> 0.2755 in 8 iterations, then constant): a cycle of P, not a fixed "
        "point, as the paper-foot plan before it had; see docs/experiments.md")))])
def test_baseline_stride_map_contracts(step_map, gait):
    # cheap: iterating P from the walked state shrinks the residual |P(x) − x| geometrically
    if gait != "normal":
        step_map = BaselineStepMap(gait)
    x = step_map.reference_from_walk(8)
    fp = fixed_point(step_map, x, max_iter=22, tol=0.0)  # 1e-3 at ~0.7 per stride
    r = np.array(fp.residuals)
    assert r[0] < 0.1 and r[-1] < 1e-3 * r[0]
    assert decay_rate(r[6:]) < 1.0
    assert step_map.n == 18 and len(step_map.names) == 18


@pytest.mark.xfail(strict=True, reason="open: for the q9 normal baseline the substep-aligned map converges "
                   "(residual 9e-11, |lambda|max 0.433, eps-check 0.433) but a 1e-6 random perturbation of its fixed "
                   "point decays at 0.58 per stride over strides 6-14, not at the largest multiplier's rate")
@pytest.mark.slow
def test_baseline_multipliers_inside_the_unit_circle_and_match_the_decay():
    res = baseline_floquet("normal")
    assert res.residual < 1e-9 and res.period == 1
    assert res.max_modulus < 1.0
    assert abs(res.max_modulus - res.max_modulus_check) < 0.01
    # independent check: a small perturbation of the fixed point, iterated through P,
    # shrinks at the rate of the largest multiplier
    m = BaselineStepMap("normal")
    m.reference_from_walk(8)
    delta = 1e-6 * np.random.default_rng(0).normal(size=m.n)
    d = perturbation_decay(m, res.x_star, delta, 14)
    rate = decay_rate(d, skip=6)
    assert rate < 1.0
    assert rate == pytest.approx(res.max_modulus, abs=0.05)


# ------------------------------------------------------------------------------- searches
class Rate:
    def __init__(self, c_star, low=0.2):
        self.c_star, self.low, self.calls = c_star, low, []

    def __call__(self, c):
        self.calls.append(c)
        return 1.0 if c <= self.c_star else self.low


@pytest.mark.parametrize("c_star", [1.7, 12.0, 55.0])
def test_success_rate_search_recovers_the_threshold(c_star):
    f = Rate(c_star)
    res = success_rate_search(f, 1.0, 64.0, 7, rel_tol=0.01, threshold=0.9)
    lo, hi = res.bracket
    assert res.status == "found" and lo <= c_star < hi and hi / lo - 1.0 <= 0.01
    assert res.critical_compliance == lo and not res.non_monotonic and res.passing_above == []
    assert [e["c"] for e in res.evaluations] == f.calls
    assert all(e["success_rate"] == f(e["c"]) for e in res.evaluations)
    c, r = res.rates()
    assert np.all(np.diff(c) >= 0) and len(c) == 7 + res.n_bisections
    assert res.grid_success_rate[0] == 1.0


def test_success_rate_threshold_is_inclusive():
    res = success_rate_search(lambda c: 0.9 if c <= 5.0 else 0.85, 1.0, 64.0, 5, rel_tol=0.05, threshold=0.9)
    assert res.status == "found" and res.bracket[0] <= 5.0 < res.bracket[1]
    assert success_rate_search(lambda c: 0.85, 1.0, 64.0, 5, 0.05).status == "below_range"
    assert success_rate_search(lambda c: 1.0, 1.0, 64.0, 5, 0.05, threshold=1.0).status == "above_range"


def test_a_resonance_notch_between_grid_points_is_found_by_an_extra_point():
    """A narrow notch (the pacing resonance: 0 % in 28-33, 100 % elsewhere) between two
    grid points passes unseen on the log grid alone; with the resonance as an extra grid
    point the passing range ends below it, and bisection brackets the notch's edge."""
    from bridgewalk_env.analysis.critical import search_grid

    def rate(c):
        return 0.0 if 28.0 <= c <= 33.0 or c > 500.0 else 1.0

    grid = search_grid(1.0, 1000.0, 16, [30.8, 2000.0, 0.5])  # points outside the range are dropped
    assert len(grid) == 17 and 30.8 in grid and np.all(np.diff(grid) > 0)
    blind = success_rate_search(rate, 1.0, 1000.0, 16, rel_tol=0.01)
    assert blind.critical_compliance > 400.0  # 25.1 and 39.8 pass: the notch is stepped over
    seen = success_rate_search(rate, 1.0, 1000.0, 16, rel_tol=0.01, extra_points=[30.8])
    assert seen.status == "found" and seen.bracket[0] < 28.0 <= seen.bracket[1] <= 28.0 * 1.01
    assert seen.non_monotonic and 39.81 == pytest.approx(min(seen.passing_above), rel=1e-3)


def test_resonance_compliances_put_f1_at_the_pacing_harmonics():
    from agents.evaluation import MarginSettings, resonance_compliances
    from bridgewalk_env.bridge.compliance import nominal_bridge
    from bridgewalk_env.gait.library import load_gait

    f_p = 1.0 / load_gait("normal").step_time
    cs = resonance_compliances("normal", 3)
    f1 = [nominal_bridge().with_compliance(c).first_frequency for c in cs]
    np.testing.assert_allclose(f1, [f_p, 2 * f_p, 3 * f_p], rtol=1e-9)
    for bad in (-1, 11, 1.5):
        with pytest.raises(ValueError, match=r"pacing_resonances must be an integer in \[0, 10\]"):
            MarginSettings(pacing_resonances=bad)


def test_success_rate_non_monotonic_reports_islands():
    def rate(c):
        return 1.0 if c <= 3.0 or 20.0 <= c <= 40.0 else 0.0

    res = success_rate_search(rate, 1.0, 64.0, 7, rel_tol=0.01)
    assert res.status == "found" and res.non_monotonic
    assert res.bracket[0] <= 3.0 < res.bracket[1]  # the island does not count
    assert res.passing_above == [c for c in res.grid if 20.0 <= c <= 40.0] and res.passing_above


def test_success_rate_search_agrees_with_the_crossing_search():
    def crosses(c):
        return c <= 9.1

    a = find_critical_compliance(crosses, 1.0, 100.0, 9, 0.02)
    b = success_rate_search(lambda c: float(crosses(c)), 1.0, 100.0, 9, 0.02, threshold=1.0)
    assert (a.status, a.bracket, a.n_bisections, a.grid_crossed) == (b.status, b.bracket, b.n_bisections,
                                                                      b.grid_crossed)


@pytest.mark.parametrize("kwargs, name", [(dict(c_min=8.0, c_max=4.0), "c_min"), (dict(c_min=4.0, c_max=4.0), "c_min"),
                                          (dict(threshold=0.0), "threshold"), (dict(threshold=1.2), "threshold"),
                                          (dict(threshold=-0.5), "threshold"), (dict(n_grid=1), "n_grid"),
                                          (dict(n_grid=2.5), "n_grid"), (dict(rel_tol=0.0), "rel_tol"),
                                          (dict(c_max=1e5), "c_max")])
def test_success_rate_bad_input(kwargs, name):
    args = dict(c_min=1.0, c_max=64.0, n_grid=5, rel_tol=0.02) | kwargs
    with pytest.raises(ValueError, match=name):
        success_rate_search(Rate(5.0), **args)


def test_success_rate_outside_unit_interval_is_refused():
    with pytest.raises(ValueError, match="success_rate"):
        success_rate_search(lambda c: 1.5, 1.0, 64.0, 5, 0.02)


def test_fig13_uses_the_one_search():
    from bridgewalk_env.analysis import critical
    from bridgewalk_env.experiments import fig13

    assert fig13.find_critical_compliance is critical.find_critical_compliance
    assert fig13.CriticalSearch is critical.CriticalSearch

"""Stability of simulated gaits: Hof's margin, Floquet multipliers, critical compliance.

Three measures (``/work/shared/DATA.md``, "Stability measures"; ``docs/experiments.md``,
"Stability measures"):

**Margin of stability** (Hof, Gazendam & Sinke 2005, *J. Biomech.* 38:1–8). The
extrapolated centre of mass of a linear inverted pendulum of length l is

    XcoM = x_com + v_com / ω0,   ω0 = √(g / l),

and the margin is b = u_max − XcoM, with u_max the anterior boundary of the base of
support, here the toe (metatarsal-head contact point) of the leading, just-landed foot.
b > 0: the XcoM lies behind the toe, and a pivot placed at the toe could still bring
the COM to rest over it (statically recoverable in Hof's sense); b < 0: it could not.
l is the body's leg length, hip to sole in upright standing
(``HumanConfig.leg_length``, the same length the simulator's fall criterion uses).
:func:`margin_of_stability` is the vectorised formula, :func:`margins_at_heel_strikes`
evaluates it at every heel strike of a recorded trajectory (DESIGN.md format).

**Floquet multipliers** of the step-to-step (stride) map P on a Poincaré section:
J[:, j] = (P(x* + ε_j e_j) − P(x* − ε_j e_j)) / (2 ε_j) (central; forward differences on
request), eigenvalues sorted by modulus; orbitally stable when max |λ| < 1.
:func:`floquet_multipliers`, :func:`step_jacobian` and :func:`fixed_point` work on any
map; :class:`BaselineStepMap` is the map of the baseline walker
(:class:`bridgewalk_env.sim.simulator.WalkSimulator`), documented there: section
just before the right foot lands, section state (q without x2, q̇, plan-clock offset,
bridge modal state η, η̇ on a bridge), P = one stride (two footsteps) later.

**Critical compliance** (:func:`find_critical_compliance`, :func:`success_rate_search`):
a log-spaced grid of ``n_grid`` compliances in [c_min, c_max], walked whole in ascending
order, then log bisection between the last passing grid point below the first failure
and that failure, until c_fail / c_pass − 1 ≤ ``rel_tol``. **Definition**: the critical
compliance is the upper end of the connected passing range that starts at the stiffest
grid point — the first failure in ascending order brackets it — because a margin must
mean "everything stiffer is safe". Passing points above the first failure (islands of
success on softer bridges, e.g. between resonances) are reported (``non_monotonic``,
``passing_above``), never counted. A compliance passes when the walker crosses
(:func:`find_critical_compliance`, the fig13 predicate) or when its success rate over
several perturbed starts reaches ``threshold`` (:func:`success_rate_search`).

Physics only: numpy at import (the simulator is imported where it is used); no
gymnasium, stable-baselines3 or torch.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from ..human.body import HumanBody

__all__ = [
    "STANDARD_GRAVITY",
    "extrapolated_com",
    "margin_of_stability",
    "detect_heel_strikes",
    "com_trajectory",
    "HeelStrikeMargins",
    "margins_at_heel_strikes",
    "check_search_range",
    "step_jacobian",
    "floquet_multipliers",
    "FixedPoint",
    "fixed_point",
    "perturbation_decay",
    "decay_rate",
    "SECTION_HEIGHT",
    "BASELINE_EPS",
    "StepMapError",
    "Section",
    "BaselineStepMap",
    "FloquetResult",
    "baseline_floquet",
    "CriticalSearch",
    "SuccessRateSearch",
    "find_critical_compliance",
    "success_rate_search",
]

STANDARD_GRAVITY = 9.81
"""m/s², the default g of :func:`margin_of_stability` (the body's own gravity,
``HumanBody.gravity``, is used by :func:`margins_at_heel_strikes`)."""


# =========================================================================== Hof's margin
def extrapolated_com(com_x, com_vx, leg_length, g: float = STANDARD_GRAVITY) -> np.ndarray:
    """Hof's extrapolated centre of mass XcoM = x + v / ω0, ω0 = √(g / l).

    Parameters
    ----------
    com_x : array_like, shape (n,) or scalar
        Forward COM position, m.
    com_vx : array_like, shape (n,) or scalar
        Forward COM velocity, m/s.
    leg_length : float or array_like broadcastable to (n,)
        Pendulum length l, m (> 0).
    g : float
        Gravitational acceleration, m/s² (> 0).

    Returns
    -------
    ndarray, shape of the broadcast inputs
        XcoM, m.
    """
    x, v = np.asarray(com_x, dtype=float), np.asarray(com_vx, dtype=float)
    l_arr = np.asarray(leg_length, dtype=float)
    if not np.all(l_arr > 0):
        raise ValueError(f"leg_length must be > 0 m, got {leg_length!r}")
    if not (math.isfinite(g) and g > 0):
        raise ValueError(f"g must be a finite number > 0 m/s², got {g!r}")
    return x + v / np.sqrt(g / l_arr)


def margin_of_stability(com_x, com_vx, bos_x, leg_length, g: float = STANDARD_GRAVITY) -> np.ndarray:
    """Hof's margin of stability b = u_max − XcoM in the forward direction.

    Parameters
    ----------
    com_x, com_vx : array_like, shape (n,) or scalar
        Forward COM position (m) and velocity (m/s).
    bos_x : array_like, shape (n,) or scalar
        Anterior boundary of the base of support u_max (the leading toe), m.
    leg_length : float or array_like
        Pendulum length l, m (> 0).
    g : float
        m/s² (> 0).

    Returns
    -------
    ndarray, shape of the broadcast inputs
        b, m. Positive: the XcoM lies behind the boundary.
    """
    return np.asarray(bos_x, dtype=float) - extrapolated_com(com_x, com_vx, leg_length, g)


def _sim_constants() -> tuple[float, float]:
    from ..sim.walk import LOAD_FRACTION, MIN_SWING_TIME

    return LOAD_FRACTION, MIN_SWING_TIME


def detect_heel_strikes(t, grf, weight: float, load_fraction: float | None = None,
                        min_swing_time: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Landings: a foot's vertical force rising above ``load_fraction`` of the body weight
    after at least ``min_swing_time`` below it.

    The rule (and its defaults) is the simulator's own (``WalkSimulator`` heel-strike
    events, :data:`bridgewalk_env.sim.walk.LOAD_FRACTION` = 5 % and ``MIN_SWING_TIME`` =
    0.1 s): the unloaded time of a foot grows by the sample step while its load is at or
    below the threshold; a sample above it with an unloaded time ≥ ``min_swing_time``
    is a landing. As in the simulator, both feet count as down when the record starts,
    and the first sample's step is taken as t[1] − t[0] (a record that starts one step
    after the start of the walk, as ``WalkSimulator.run(record=True)`` writes it).

    Parameters
    ----------
    t : array_like, shape (n,)
        Sample times, s, increasing.
    grf : array_like, shape (n, 2, 2)
        Surface force on each foot (right, left) × (Fx, Fy), N.
    weight : float
        Body weight, N.
    load_fraction : float, optional
        Threshold as a fraction of ``weight`` (0 < f < 1).
    min_swing_time : float, optional
        s (>= 0).

    Returns
    -------
    index : ndarray of int, shape (k,)
        Sample of each landing, in time order.
    foot : ndarray of int, shape (k,)
        0 right, 1 left.
    """
    t = np.asarray(t, dtype=float)
    grf = np.asarray(grf, dtype=float)
    if t.ndim != 1 or t.shape[0] < 2:
        raise ValueError(f"t must have shape (n,) with n >= 2, got {t.shape}")
    if grf.shape != (t.shape[0], 2, 2):
        raise ValueError(f"grf must have shape (n, 2, 2) = {(t.shape[0], 2, 2)}, got {grf.shape}")
    lf, ms = _sim_constants()
    lf = lf if load_fraction is None else float(load_fraction)
    ms = ms if min_swing_time is None else float(min_swing_time)
    if not 0.0 < lf < 1.0:
        raise ValueError(f"load_fraction must lie in (0, 1), got {lf}")
    if not ms >= 0.0:
        raise ValueError(f"min_swing_time must be >= 0 s, got {ms}")
    if not weight > 0:
        raise ValueError(f"weight must be > 0 N, got {weight}")
    dt = np.diff(t, prepend=2.0 * t[0] - t[1])
    loaded = grf[:, :, 1] > lf * weight
    unloaded = np.zeros(2)
    idx, feet = [], []
    for i in range(t.shape[0]):
        for f in (0, 1):
            if not loaded[i, f]:
                unloaded[f] += dt[i]
                continue
            if unloaded[f] >= ms:
                idx.append(i)
                feet.append(f)
            unloaded[f] = 0.0
    return np.array(idx, dtype=np.int64), np.array(feet, dtype=np.int64)


def com_trajectory(body: "HumanBody", q, qd) -> tuple[np.ndarray, np.ndarray]:
    """Whole-body COM position and velocity along a trajectory.

    The velocity is the mass-weighted sum of the segment COM velocities R q̇
    (:meth:`HumanBody.center_of_mass`), not a difference quotient.

    Parameters
    ----------
    body : HumanBody
    q, qd : array_like, shape (n, 9)

    Returns
    -------
    pos, vel : ndarray, shape (n, 2)
        m and m/s.
    """
    q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
    if q.ndim != 2 or q.shape[1] != 9 or qd.shape != q.shape:
        raise ValueError(f"q and qd must have the same shape (n, 9), got {q.shape} and {qd.shape}")
    pos, vel = np.empty((q.shape[0], 2)), np.empty((q.shape[0], 2))
    for i in range(q.shape[0]):
        pos[i], vel[i] = body.center_of_mass(q[i], qd[i])
    return pos, vel


@dataclass
class HeelStrikeMargins:
    """Hof's margin at every heel strike of a trajectory (:func:`margins_at_heel_strikes`).

    Arrays have shape (k,), one entry per heel strike, in time order.
    """

    t: np.ndarray
    """Time of the heel-strike sample, s."""
    index: np.ndarray
    """Sample index in the trajectory."""
    foot: np.ndarray
    """0 right, 1 left: the foot that landed (the leading foot)."""
    com_x: np.ndarray
    """Whole-body COM x, m."""
    com_vx: np.ndarray
    """Whole-body COM forward velocity, m/s."""
    xcom: np.ndarray
    """Extrapolated COM, m."""
    toe_x: np.ndarray
    """x of the landed foot's toe contact point (u_max), m."""
    margin: np.ndarray
    """b = toe_x − xcom, m."""
    leg_length: float
    """l, m."""
    omega0: float
    """√(g / l), rad/s."""

    def summary(self) -> dict[str, Any]:
        """n, mean and min of b (m; None without strikes), and the time and foot of the min."""
        n = int(self.margin.shape[0])
        if n == 0:
            return {"n": 0, "mean": None, "min": None, "std": None, "t_min": None, "foot_min": None,
                    "leg_length": self.leg_length, "omega0": self.omega0}
        k = int(np.argmin(self.margin))
        return {"n": n, "mean": float(self.margin.mean()), "min": float(self.margin[k]),
                "std": float(self.margin.std()), "t_min": float(self.t[k]), "foot_min": int(self.foot[k]),
                "leg_length": self.leg_length, "omega0": self.omega0}


def margins_at_heel_strikes(body: "HumanBody", t, q, qd, grf, leg_length: float | None = None,
                            load_fraction: float | None = None,
                            min_swing_time: float | None = None) -> HeelStrikeMargins:
    """Hof's margin of stability at each heel strike of a recorded walk.

    Heel strikes by :func:`detect_heel_strikes` (the simulator's rule); at each one the
    whole-body COM and its velocity (:func:`com_trajectory`) and the toe x of the foot
    that landed (its ``toe`` contact point, :meth:`HumanBody.point_position`) give
    b = x_toe − (x_com + v_com/ω0), ω0 = √(g/l), g = ``body.gravity``.

    Parameters
    ----------
    body : HumanBody
    t : array_like, shape (n,)
        s.
    q, qd : array_like, shape (n, 9)
        Coordinates and rates (DESIGN.md order).
    grf : array_like, shape (n, 2, 2)
        Surface force on each foot (right, left) × (Fx, Fy), N.
    leg_length : float, optional
        l, m; default the body's hip-to-sole standing height ``body.config.leg_length``.
    load_fraction, min_swing_time : float, optional
        Heel-strike rule, defaults of the simulator.

    Returns
    -------
    HeelStrikeMargins
    """
    t = np.asarray(t, dtype=float)
    q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
    if q.shape != (t.shape[0], 9) or qd.shape != q.shape:
        raise ValueError(f"q and qd must have shape (n, 9) = {(t.shape[0], 9)}, got {q.shape} and {qd.shape}")
    idx, foot = detect_heel_strikes(t, grf, body.weight, load_fraction, min_swing_time)
    l_leg = float(body.config.leg_length if leg_length is None else leg_length)
    g = float(body.gravity)
    com_x, com_vx, toe_x = np.empty(len(idx)), np.empty(len(idx)), np.empty(len(idx))
    for k, (i, f) in enumerate(zip(idx, foot)):
        pos, vel = body.center_of_mass(q[i], qd[i])
        com_x[k], com_vx[k] = pos[0], vel[0]
        toe_x[k] = body.point_position(q[i], ("foot_r", "foot_l")[f], body.tree.contact_local[2 * f + 1])[0]
    xcom = extrapolated_com(com_x, com_vx, l_leg, g)
    return HeelStrikeMargins(t=t[idx], index=idx, foot=foot, com_x=com_x, com_vx=com_vx, xcom=xcom, toe_x=toe_x,
                             margin=toe_x - xcom, leg_length=l_leg, omega0=math.sqrt(g / l_leg))


# ====================================================================== Floquet multipliers
StepMap = Callable[[np.ndarray], np.ndarray]


def _steps(x_star: np.ndarray, eps, scale) -> np.ndarray:
    n = x_star.shape[0]
    e = np.broadcast_to(np.asarray(eps, dtype=float), (n,)).copy()
    if scale is not None:
        s = np.asarray(scale, dtype=float)
        if s.shape != (n,):
            raise ValueError(f"scale must have shape ({n},), got {s.shape}")
        e = e * s
    if not np.all(np.isfinite(e) & (e > 0)):
        raise ValueError(f"eps (times scale) must be finite and > 0 for every coordinate, got {e}")
    return e


def _as_state(x, name: str) -> np.ndarray:
    x = np.array(x, dtype=float, copy=True)
    if x.ndim != 1 or x.shape[0] < 1 or not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must be a finite vector of shape (n,), got {x!r}")
    return x


def step_jacobian(step_map: StepMap, x_star, eps=1e-6, central: bool = True, scale=None) -> np.ndarray:
    """Finite-difference Jacobian of a map P at x*.

    J[:, j] = (P(x* + ε_j e_j) − P(x* − ε_j e_j)) / (2 ε_j) with ``central``, else
    (P(x* + ε_j e_j) − P(x*)) / ε_j (DATA.md), where ε_j = eps_j · scale_j.

    Parameters
    ----------
    step_map : callable, (n,) -> (n,)
    x_star : array_like, shape (n,)
    eps : float or array_like, shape (n,)
        Relative step per coordinate (> 0).
    central : bool
    scale : array_like, shape (n,), optional
        Typical size of each coordinate (units of x); the step is eps · scale.

    Returns
    -------
    ndarray, shape (n, n)
    """
    x0 = _as_state(x_star, "x_star")
    n = x0.shape[0]
    e = _steps(x0, eps, scale)
    J = np.empty((n, n))
    p0 = None if central else np.asarray(step_map(x0.copy()), dtype=float)
    for j in range(n):
        xp = x0.copy()
        xp[j] += e[j]
        pp = np.asarray(step_map(xp), dtype=float)
        if pp.shape != (n,):
            raise ValueError(f"step_map must return shape ({n},), got {pp.shape}")
        if central:
            xm = x0.copy()
            xm[j] -= e[j]
            J[:, j] = (pp - np.asarray(step_map(xm), dtype=float)) / (2.0 * e[j])
        else:
            J[:, j] = (pp - p0) / e[j]
    return J


def _sorted_eigenvalues(J: np.ndarray) -> np.ndarray:
    lam = np.linalg.eigvals(J)
    return lam[np.argsort(-np.abs(lam), kind="stable")]


def floquet_multipliers(step_map: StepMap, x_star, eps=1e-6, central: bool = True, scale=None,
                        return_jacobian: bool = False):
    """Floquet multipliers: eigenvalues of the finite-difference Jacobian of P at x*.

    Parameters
    ----------
    step_map : callable, (n,) -> (n,)
        The step-to-step map P.
    x_star : array_like, shape (n,)
        The fixed point (P(x*) = x*; see :func:`fixed_point`).
    eps, central, scale
        As :func:`step_jacobian`.
    return_jacobian : bool
        Also return J.

    Returns
    -------
    multipliers : ndarray of complex, shape (n,)
        Sorted by modulus, largest first. Orbitally stable when |λ_0| < 1.
    J : ndarray, shape (n, n)
        Only with ``return_jacobian``.
    """
    J = step_jacobian(step_map, x_star, eps, central, scale)
    lam = _sorted_eigenvalues(J)
    return (lam, J) if return_jacobian else lam


@dataclass
class FixedPoint:
    """Outcome of :func:`fixed_point`."""

    x: np.ndarray
    """The iterate whose residual is reported, shape (n,)."""
    residual: float
    """max_j |P^k(x) − x|_j / scale_j, k = ``period``."""
    n_iter: int
    """Map evaluations."""
    converged: bool
    """residual <= tol."""
    residuals: list[float] = field(default_factory=list)
    """max_j |P(x_i) − x_i|_j / scale_j of every iterate."""
    period: int = 1
    """1: a fixed point; k > 1: x is a point of a period-k orbit (P^k(x) = x)."""


def fixed_point(step_map: StepMap, x0, max_iter: int = 50, tol: float = 1e-9, scale=None,
                jacobian: np.ndarray | None = None, max_period: int = 1) -> FixedPoint:
    """A fixed point of P by iteration x ← P(x) (a stable gait converges like |λ_max|^k).

    With ``jacobian`` (J ≈ ∂P/∂x near the fixed point) the update is the chord-Newton
    step x ← x − (J − I)⁻¹ (P(x) − x) instead. With ``max_period`` > 1 the plain
    iteration also stops on a period-k orbit, k <= max_period (|x_i − x_(i−k)| <= tol):
    a discontinuous map (the simulator's, see :class:`BaselineStepMap`) can settle
    on one instead of a fixed point.

    Parameters
    ----------
    step_map : callable, (n,) -> (n,)
    x0 : array_like, shape (n,)
    max_iter : int
        At most this many evaluations of P (>= 1).
    tol : float
        Stop when the scaled residual is <= tol.
    scale : array_like, shape (n,), optional
        Default ones.
    jacobian : ndarray, shape (n, n), optional
    max_period : int
        >= 1; only without ``jacobian``.

    Returns
    -------
    FixedPoint
    """
    x = _as_state(x0, "x0")
    n = x.shape[0]
    s = np.ones(n) if scale is None else _steps(x, 1.0, scale)
    if int(max_iter) != max_iter or max_iter < 1:
        raise ValueError(f"max_iter must be an integer >= 1, got {max_iter!r}")
    if int(max_period) != max_period or max_period < 1:
        raise ValueError(f"max_period must be an integer >= 1, got {max_period!r}")
    step = None
    if jacobian is not None:
        jac = np.asarray(jacobian, dtype=float)
        if jac.shape != (n, n):
            raise ValueError(f"jacobian must have shape ({n}, {n}), got {jac.shape}")
        step = np.linalg.inv(jac - np.eye(n))
        max_period = 1
    res: list[float] = []
    hist = [x]
    for k in range(int(max_iter)):
        px = np.asarray(step_map(x.copy()), dtype=float)
        res.append(float(np.max(np.abs(px - x) / s)))
        hist.append(px)
        for period in range(1, min(int(max_period), len(hist) - 1) + 1):
            r = float(np.max(np.abs(hist[-1] - hist[-1 - period]) / s))
            if r <= tol:
                return FixedPoint(hist[-1 - period], r, k + 1, True, res, period)
        if k == max_iter - 1:
            return FixedPoint(x, res[-1], k + 1, False, res)
        x = px if step is None else x - step @ (px - x)
    raise AssertionError("unreachable")  # pragma: no cover


def perturbation_decay(step_map: StepMap, x_star, delta, n_iter: int, scale=None) -> np.ndarray:
    """Distances max_j |P^k(x* + δ) − x*|_j / scale_j, k = 0 … n_iter.

    An independent check of the multipliers: for small δ the distance shrinks like
    |λ_max|^k once the faster modes have died out (:func:`decay_rate`).

    Parameters
    ----------
    step_map : callable
    x_star, delta : array_like, shape (n,)
    n_iter : int
    scale : array_like, shape (n,), optional

    Returns
    -------
    ndarray, shape (n_iter + 1,)
    """
    x0 = _as_state(x_star, "x_star")
    s = np.ones(x0.shape[0]) if scale is None else _steps(x0, 1.0, scale)
    x = x0 + np.asarray(delta, dtype=float)
    out = [float(np.max(np.abs(x - x0) / s))]
    for _ in range(int(n_iter)):
        x = np.asarray(step_map(x), dtype=float)
        out.append(float(np.max(np.abs(x - x0) / s)))
    return np.array(out)


def decay_rate(distances, skip: int = 0) -> float:
    """Mean contraction per iteration, exp(slope) of a least-squares line through
    log(distances[skip:]) against the iteration number.

    Parameters
    ----------
    distances : array_like, shape (m,)
        Positive distances (e.g. :func:`perturbation_decay`), m - skip >= 2.
    skip : int
        Leading entries to ignore (the transient of the faster modes).

    Returns
    -------
    float
    """
    d = np.asarray(distances, dtype=float)[int(skip):]
    if d.shape[0] < 2 or not np.all(d > 0):
        raise ValueError("decay_rate needs at least 2 positive distances after skip")
    k = np.arange(d.shape[0], dtype=float)
    slope = np.polyfit(k, np.log(d), 1)[0]
    return float(np.exp(slope))


# ------------------------------------------------------------------- the baseline's map
class StepMapError(RuntimeError):
    """The walker fell, or did not reach the next section in time."""


@dataclass
class Section:
    """One crossing of the Poincaré section by the simulated walker."""

    x: np.ndarray
    """Section coordinates, shape (n,) (:attr:`BaselineStepMap.names`)."""
    x2: float
    """Torso x at the crossing, m."""
    t: float
    """Simulator time of the crossing, s (interpolated between substeps)."""
    clock: float
    """Plan clock at the crossing, s."""
    touchdown: int
    """Index of the nearest planned right touchdown in ``plan.touchdowns``."""
    ctrl_state: np.ndarray
    """The simulator's controller state after the crossing's substep (timers, force memory)."""


#: height above the surface of the right foot's lowest contact point that defines the
#: section, m: ≈ 10–15 ms before it lands; elsewhere in the swing the foot is ≥ 10 mm up
SECTION_HEIGHT = 0.005
#: default finite-difference step of :class:`BaselineStepMap`, relative to its ``scale``
#: (small enough that no contact onset or phase reset moves across a substep; see there)
BASELINE_EPS = 1e-6


class BaselineStepMap:
    """The stride map P of the baseline walker (eq. 13 + balance) on rigid ground or a bridge.

    **Section.** The right foot's lowest contact point (heel or toe) descending through
    ``section_height`` (5 mm) above the surface under it (the deck where it is), once
    the foot has been unloaded for the simulator's ``MIN_SWING_TIME`` (a swing, not a
    contact bounce) and has landed since the last crossing: the instant, about 10–15 ms
    before the right heel strike, at which nothing in the simulator switches. The
    heel-strike event itself (load through 5 % of body weight) would be a poor section:
    the contact damper and the plan-clock reset switch on at a substep there. The
    crossing is found between two substeps and the state linearly interpolated; the
    simulator runs with ``ctrl_dt = dt``, and P restarts it at the section state.

    **Section state** x (``names``): y2, φ2, ψ1…ψ6 (q without x2: on rigid ground the
    walk is invariant to a shift in x), q̇ (9), the plan-clock offset from the nearest
    planned right touchdown (s), and on a bridge the modal state η, η̇ (n_modes each).
    P(x) is the state at the next crossing before the *same* planned touchdown, one
    stride (two footsteps) later: for the normal gait the next crossing; legs-together's
    right foot lands twice per stride, at two phases (``plan.touchdowns``), and P skips
    the other one. Crossings farther than the phase-reset window (0.3 T) from every
    planned touchdown (a foot set down out of phase; legs-together does so now and then)
    are not section crossings.

    **Controller state at the section.** ``ctrl_state`` holds (i) the feet's unloaded
    timers, which act only through the ≥ ``MIN_SWING_TIME`` tests (no effect on P near
    the orbit), and (ii) the last substep's contact force per point, which the balance
    law uses only through the legs' load shares: with the right foot in the air (0 N)
    and the left loaded these are exactly 0 and 1 whatever the force, so P does not
    depend on it. Both are restored from the reference crossing. The plan clock does
    matter and is a coordinate: it runs free between the section and the right foot's
    landing, where the phase reset snaps it to the planned touchdown, so an offset at the
    section is mostly forgotten within the stride (a multiplier near 0).

    **The discrete simulator (known limit).** Contact onset (the damper switches on at a
    whole substep, whatever the depth) and the phase reset happen on the 1 ms substep
    grid, so P is piecewise smooth: it jumps wherever a perturbation moves an onset
    across a substep boundary, by up to ~0.03 rad/s in the joint rates (the same
    amount by which the simulator's own walk, whose substep grid is not aligned with
    the section, wanders stride to stride around the fixed point of P). Between jumps
    (perturbations ≲ 1e-5) P is smooth: the default ε = 1e-6 × ``scale`` differentiates
    that branch — the exact Jacobian of the simulator as implemented, with the grid
    aligned at the section; ε = 1e-7 gives the same multipliers to ~1e-3. Larger ε
    mixes in the jumps (at 1e-4 the "multipliers" exceed 1). What continuous-time
    multipliers would need is in docs/experiments.md ("Stability measures").

    **On a bridge** the walk is not invariant in x (the deck under the feet changes):
    there is no periodic orbit and no fixed point. P then maps a section state at the
    reference position x2 (the torso x of :meth:`reference_from_walk`) one stride on,
    and the eigenvalues of its Jacobian at the walked state are a frozen-position
    approximation (the local contraction of one stride there), not Floquet multipliers.

    Parameters
    ----------
    gait : str
        'normal' or 'legs-together'.
    bridge : Bridge, optional
        None: rigid ground.
    body : HumanBody, optional
    dt : float, optional
        Physics substep, s (the control step equals it); default the simulator's 1 ms.
    section_height : float
        m (> 0).
    approach : float
        With a bridge: torso start before the first deck node, m.
    """

    def __init__(self, gait: str = "normal", bridge=None, body=None, dt: float | None = None,
                 section_height: float = SECTION_HEIGHT, approach: float = 1.1):
        from ..sim.body_sim import DEFAULT_DT
        from ..sim.simulator import WalkSimulator
        from ..sim.walk import MIN_SWING_TIME, RESET_WINDOW

        dt = DEFAULT_DT if dt is None else float(dt)
        if not section_height > 0:
            raise ValueError(f"section_height must be > 0 m, got {section_height}")
        self.sim = WalkSimulator(gait, body=body, bridge=bridge, dt=dt, ctrl_dt=dt, approach=approach)
        self.gait = self.sim.plan.name
        self.body = self.sim.body
        self.section_height = float(section_height)
        self._min_swing = float(MIN_SWING_TIME)
        plan = self.sim.plan
        self.period = 2.0 * plan.step_time
        self._window = RESET_WINDOW * plan.step_time
        self._touchdowns = np.asarray(plan.touchdowns if len(plan.touchdowns) else (0.0,), dtype=float)
        self.n_modes = int(self.sim.eta.shape[0])
        self._foot_local = self.body.tree.contact_local[:2].copy()
        self._ref: dict[str, Any] | None = None

    # ------------------------------------------------------------------ layout
    @property
    def names(self) -> list[str]:
        """Section coordinates, in order."""
        q = ["y2", "phi2", "psi1", "psi2", "psi3", "psi4", "psi5", "psi6"]
        qd = ["x2_dot", "y2_dot", "phi2_dot"] + [f"psi{i}_dot" for i in range(1, 7)]
        modes = [f"eta{k + 1}" for k in range(self.n_modes)] + [f"eta{k + 1}_dot" for k in range(self.n_modes)]
        return q + qd + ["clock_offset"] + modes

    @property
    def n(self) -> int:
        """Dimension of the section state: 18 + 2 n_modes."""
        return 18 + 2 * self.n_modes

    @property
    def crossings_per_stride(self) -> int:
        """Right-foot section crossings per stride: the planned right touchdowns."""
        return int(self._touchdowns.shape[0])

    @property
    def scale(self) -> np.ndarray:
        """Typical size of each coordinate, shape (n,): 1 (m, rad, m/s, rad/s, s) for the
        body and the clock; for mode k the static η_k under the body weight at midspan
        (m·√kg) and ω_k times it for η̇_k."""
        s = np.ones(self.n)
        if self.n_modes:
            from ..bridge.kernels import deck_load_add

            kd = self.sim.kdata
            p = np.zeros(self.n_modes)
            mid = kd.deck_x0 + 0.5 * kd.deck_dx * kd.n_deck_elements
            deck_load_add(mid, 0.0, -self.body.weight, kd.deck_x0, kd.deck_dx, kd.deck_phi, p)
            eta = np.maximum(np.abs(p) / kd.omega ** 2, 1e-12)
            s[18:18 + self.n_modes] = eta
            s[18 + self.n_modes:] = eta * kd.omega
        return s

    # --------------------------------------------------------------- internals
    def _nearest_touchdown(self, clock: float) -> tuple[int, float]:
        """(index in plan.touchdowns, plan time) of the planned right touchdown nearest ``clock``."""
        P = self.period
        base = P * math.floor(clock / P)
        cands = [(j, base + P * (td + k)) for j, td in enumerate(self._touchdowns) for k in (-1, 0, 1)]
        return min(cands, key=lambda c: abs(c[1] - clock))

    def _height(self) -> float:
        """Lowest right-foot contact point above the surface under it, m."""
        sim, b = self.sim, self.body
        hmin = math.inf
        for c in (0, 1):
            p = b.point_position(sim.q, "foot_r", self._foot_local[c])
            uy = 0.0
            if self.n_modes:
                from ..bridge.kernels import deck_surface

                kd = sim.kdata
                uy = deck_surface(float(p[0]), sim.eta, sim.etad, kd.deck_x0, kd.deck_dx, kd.deck_phi)[0]
            hmin = min(hmin, float(p[1] - uy))
        return hmin

    def _advance(self, n_cross: int, seen_landing: bool, touchdown: int | None = None) -> list[Section]:
        """Step until ``n_cross`` section crossings (before planned touchdown ``touchdown``
        only, if given) have been seen. A crossing counts only after the right foot has
        landed since the start or the last crossing."""
        sim, delta = self.sim, self.section_height
        out: list[Section] = []
        n_strides = n_cross if touchdown is not None else math.ceil(n_cross / self.crossings_per_stride)
        t_limit = sim.t + 3.0 * self.period * n_strides
        h_prev = None
        while len(out) < n_cross:
            if sim.t > t_limit:
                raise StepMapError(f"no section crossing within 3 strides ({3.0 * self.period:.2f} s) per stride")
            armed = seen_landing and sim.ctrl_state[0] >= self._min_swing
            if armed:
                if h_prev is None:
                    h_prev = self._height()
                snap = (sim.q.copy(), sim.qd.copy(), float(sim.clock[0]), sim.eta.copy(), sim.etad.copy(), sim.t)
            if not sim.step():
                raise StepMapError(f"the walker fell: {sim.fall_reason}")
            if sim.ctrl_state[0] == 0.0:  # the right foot carries load
                seen_landing = True
            if not armed:
                h_prev = None
                continue
            h = self._height()
            if not h_prev > delta >= h:
                h_prev = h
                continue
            frac = (h_prev - delta) / (h_prev - h)
            seen_landing, h_prev = False, None
            q0, qd0, c0, e0, ed0, t0 = snap
            q, qd = q0 + frac * (sim.q - q0), qd0 + frac * (sim.qd - qd0)
            clock = c0 + frac * (float(sim.clock[0]) - c0)
            eta, etad = e0 + frac * (sim.eta - e0), ed0 + frac * (sim.etad - ed0)
            j, anchor = self._nearest_touchdown(clock)
            if abs(clock - anchor) > self._window:
                continue  # out of phase: not a touchdown the plan expects
            if touchdown is not None and j != touchdown:
                continue
            x = np.concatenate([q[1:], qd, [clock - anchor], eta, etad])
            out.append(Section(x, float(q[0]), t0 + frac * (sim.t - t0), clock, j, sim.ctrl_state.copy()))
        return out

    # ------------------------------------------------------------------ public
    def walk_sections(self, n_strides: int, seed: int | None = None, perturb: bool = False) -> list[Section]:
        """Walk from the simulator's start (nominal, or perturbed with ``seed``) and return the
        section crossings of ``n_strides`` strides (``crossings_per_stride`` each).

        Raises
        ------
        StepMapError
            If the walker falls or stops crossing the section.
        """
        if int(n_strides) != n_strides or n_strides < 1:
            raise ValueError(f"n_strides must be an integer >= 1, got {n_strides!r}")
        self.sim.reset(seed=seed, perturb=perturb)
        return self._advance(int(n_strides) * self.crossings_per_stride, seen_landing=True)

    def reference_from_walk(self, n_strides: int = 8, touchdown: int = 0, seed: int | None = None,
                            perturb: bool = False) -> np.ndarray:
        """Walk ``n_strides`` strides and take the last crossing before planned touchdown
        ``touchdown`` as the reference: its x2 and controller state are used by
        :meth:`load`. Returns its section state, shape (n,) (on rigid ground a good start
        for :func:`fixed_point`)."""
        if touchdown not in range(self.crossings_per_stride):
            raise ValueError(f"touchdown must be in range({self.crossings_per_stride}), got {touchdown!r}")
        secs = [s for s in self.walk_sections(n_strides, seed, perturb) if s.touchdown == touchdown]
        ref = secs[-1]
        self._ref = {"x2": ref.x2, "anchor": self._nearest_touchdown(ref.clock)[1], "t": ref.t,
                     "touchdown": touchdown, "ctrl_state": ref.ctrl_state.copy()}
        return ref.x

    @property
    def reference(self) -> dict[str, Any]:
        """The reference crossing: x2 (m), clock anchor (s), t (s), touchdown, ctrl_state."""
        if self._ref is None:
            raise RuntimeError("no reference crossing: call reference_from_walk() first")
        return dict(self._ref)

    def load(self, x) -> None:
        """Put the simulator in the section state ``x`` at the reference position."""
        ref = self.reference
        x = np.asarray(x, dtype=float)
        if x.shape != (self.n,):
            raise ValueError(f"x must have shape ({self.n},), got {x.shape}")
        sim = self.sim
        sim.reset()
        sim.q = np.r_[ref["x2"], x[:8]]
        sim.qd = x[8:17].copy()
        sim.clock = np.array([ref["anchor"] + x[17]])
        sim.ctrl_state = ref["ctrl_state"].copy()
        sim.eta = x[18:18 + self.n_modes].copy()
        sim.etad = x[18 + self.n_modes:].copy()
        sim.t = ref["t"]

    def __call__(self, x) -> np.ndarray:
        """P(x): the section state one stride after the section state ``x``, shape (n,).

        Raises
        ------
        StepMapError
        """
        self.load(x)
        return self._advance(1, seen_landing=False, touchdown=self._ref["touchdown"])[0].x

    def walk_on(self, x, n_strides: int) -> list[Section]:
        """Load ``x`` and walk on without restarting: the crossings before the reference
        touchdown over ``n_strides`` strides (the simulator's own walk from that state,
        its substep grid not re-aligned at each crossing as P does)."""
        self.load(x)
        return self._advance(int(n_strides), seen_landing=False, touchdown=self._ref["touchdown"])


@dataclass
class FloquetResult:
    """Outcome of :func:`baseline_floquet`."""

    gait: str
    compliance: float | None
    """None: rigid ground."""
    multipliers: np.ndarray
    """Eigenvalues of ∂P^k/∂x (k = ``period``), sorted by modulus, largest first, shape (n,)."""
    max_modulus: float
    """|λ_0|^(1/k): the largest multiplier per stride."""
    max_modulus_check: float
    """The same with ε / 10 (agreement shows the Jacobian is taken on one smooth branch)."""
    x_star: np.ndarray
    """The section state the Jacobian was taken at, shape (n,)."""
    residual: float
    """max_j |P(x*) − x*|_j / scale_j (not small on a bridge: no fixed point there)."""
    jacobian: np.ndarray
    eps: np.ndarray
    """Absolute steps, shape (n,)."""
    names: list[str]
    n_iter: int = 0
    """Map evaluations of the fixed-point search."""
    period: int = 1
    """Strides of the orbit the Jacobian is taken on (1: a fixed point)."""

    def to_dict(self) -> dict[str, Any]:
        return {"gait": self.gait, "compliance": self.compliance, "max_modulus": self.max_modulus,
                "max_modulus_check": self.max_modulus_check, "multipliers_abs": np.abs(self.multipliers).tolist(),
                "residual": self.residual, "n_iter": self.n_iter, "period": self.period, "names": self.names}


def baseline_floquet(gait: str = "normal", compliance: float | None = None, eps_rel: float = BASELINE_EPS,
                     n_settle: int = 8, max_iter: int = 80, tol: float = 1e-10, central: bool = True,
                     check: bool = True, max_period: int = 6,
                     step_map: BaselineStepMap | None = None) -> FloquetResult:
    """Floquet multipliers of the baseline walker's stride map (:class:`BaselineStepMap`).

    Walks ``n_settle`` strides from the nominal start; on rigid ground then iterates P to
    its fixed point (``max_iter``, ``tol``) — or to a period-k orbit, k <= ``max_period``
    (the previous legs-together plan settled on a 4-stride cycle of the discrete map: its
    fixed point lay across a substep jump; the current one has a fixed point) — and
    differentiates P^k there; ``max_modulus`` is then |λ_max(∂P^k/∂x)|^(1/k), per stride.
    On a bridge of ``compliance`` c it differentiates P at the walked state (no fixed
    point exists there, see the class notes).

    Parameters
    ----------
    gait : str
    compliance : float, optional
        None: rigid ground; else the default bridge with this compliance.
    eps_rel : float
        Step relative to :attr:`BaselineStepMap.scale` (clock: s).
    n_settle, max_iter, tol, central, max_period
    check : bool
        Also compute max |λ| with ``eps_rel / 10`` (``max_modulus_check``; NaN if not).
    step_map : BaselineStepMap, optional
        Reuse a map (its bridge must match ``compliance``).

    Returns
    -------
    FloquetResult
    """
    if step_map is None:
        bridge = None
        if compliance is not None:
            from ..experiments.common import make_bridge

            bridge = make_bridge(compliance)
        step_map = BaselineStepMap(gait, bridge=bridge)
    x = step_map.reference_from_walk(n_settle)
    scale = step_map.scale
    eps = eps_rel * scale
    n_iter, period = 0, 1
    if compliance is None:
        fp = fixed_point(step_map, x, max_iter=max_iter, tol=tol, scale=scale, max_period=max_period)
        n_iter, x, period, residual = fp.n_iter, fp.x, fp.period, fp.residual
    else:
        residual = float(np.max(np.abs(step_map(x) - x) / scale))

    def p_k(y: np.ndarray) -> np.ndarray:
        for _ in range(period):
            y = step_map(y)
        return y

    J = step_jacobian(p_k, x, eps, central)
    lam = _sorted_eigenvalues(J)
    per_stride = float(abs(lam[0])) ** (1.0 / period)
    chk = math.nan
    if check:
        chk = float(abs(_sorted_eigenvalues(step_jacobian(p_k, x, 0.1 * eps, central))[0])) ** (1.0 / period)
    return FloquetResult(gait=step_map.gait, compliance=compliance, multipliers=lam, max_modulus=per_stride,
                         max_modulus_check=chk, x_star=x, residual=residual, jacobian=J, eps=eps,
                         names=step_map.names, n_iter=n_iter, period=period)


# ===================================================================== critical compliance
@dataclass
class CriticalSearch:
    """Outcome of :func:`find_critical_compliance`."""

    status: str
    """found, below_range or above_range."""
    critical_compliance: float | None
    """Largest compliance seen to cross at the end of the search (None if below_range)."""
    bracket: tuple[float | None, float | None]
    """(largest crossing c, smallest failing c) of the final bracket."""
    grid: list[float]
    grid_crossed: list[bool | None]
    """Per grid point: crossed, or None where not evaluated (above the first failure)."""
    evaluations: list[dict[str, Any]] = field(default_factory=list)
    """Every evaluation in order: c, crossed, stage (grid / bisection)."""
    n_bisections: int = 0
    rel_tol: float = 0.0
    non_monotonic: bool = False
    c_range: tuple[float, float] = (0.0, 0.0)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class SuccessRateSearch(CriticalSearch):
    """Outcome of :func:`success_rate_search`: a :class:`CriticalSearch` whose ``crossed``
    means "success rate ≥ threshold", plus the rates.

    ``evaluations`` entries carry c, success_rate, crossed (= passed) and stage.
    """

    threshold: float = 0.9
    grid_success_rate: list[float | None] = field(default_factory=list)
    """Per grid point, None where not evaluated."""
    passing_above: list[float] = field(default_factory=list)
    """Passing grid compliances above the first failure (islands; not counted)."""

    def rates(self) -> tuple[np.ndarray, np.ndarray]:
        """(c, success rate) of every evaluation, sorted by c, shape (m,) each (for a plot)."""
        pairs = sorted((e["c"], e["success_rate"]) for e in self.evaluations)
        return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])


def check_search_range(c_min, c_max, n_grid, rel_tol) -> tuple[float, float]:
    """(c_min, c_max) checked with the grid size and tolerance of a search.

    Raises
    ------
    ConfigError
        (a ValueError) naming the bad parameter and its allowed range.
    """
    from ..config import ConfigError, check_range
    from ..sim.man_bridge import COMPLIANCE_RANGE

    c_min, c_max = check_range("c_min", c_min, *COMPLIANCE_RANGE), check_range("c_max", c_max, *COMPLIANCE_RANGE)
    if not c_min < c_max:
        raise ConfigError(f"c_min must be < c_max, got {c_min} and {c_max}")
    if int(n_grid) != n_grid or n_grid < 2:
        raise ConfigError(f"n_grid must be an integer >= 2, got {n_grid}")
    if not 0.0 < rel_tol < 1.0:
        raise ConfigError(f"rel_tol must lie in (0, 1), got {rel_tol}")
    return c_min, c_max


def _grid_bisection(passes: Callable[[float, str], bool], c_min: float, c_max: float, n_grid: int,
                    rel_tol: float, max_bisections: int, check_all_grid: bool) -> dict[str, Any]:
    """The search of :func:`find_critical_compliance` on a predicate ``passes(c, stage)``."""
    grid = [float(c) for c in np.geomspace(c_min, c_max, int(n_grid))]
    grid_ok: list[bool | None] = [None] * len(grid)
    first_fail = None
    for i, c in enumerate(grid):
        if first_fail is not None and not check_all_grid:
            break
        grid_ok[i] = passes(c, "grid")
        if not grid_ok[i] and first_fail is None:
            first_fail = i
    base = dict(grid=grid, grid_crossed=grid_ok, rel_tol=float(rel_tol), c_range=(c_min, c_max))
    if first_fail is None:
        return dict(status="above_range", critical_compliance=None, bracket=(grid[-1], None), **base)
    non_mono = any(ok for ok in grid_ok[first_fail + 1:] if ok is not None)
    if first_fail == 0:
        return dict(status="below_range", critical_compliance=None, bracket=(None, grid[0]), non_monotonic=non_mono,
                    **base)
    lo, hi = grid[first_fail - 1], grid[first_fail]
    n = 0
    while hi / lo - 1.0 > rel_tol and n < max_bisections:
        mid = math.sqrt(lo * hi)
        if passes(mid, "bisection"):
            lo = mid
        else:
            hi = mid
        n += 1
    return dict(status="found", critical_compliance=lo, bracket=(lo, hi), n_bisections=n, non_monotonic=non_mono,
                **base)


def find_critical_compliance(crosses: Callable[[float], bool], c_min: float, c_max: float, n_grid: int,
                             rel_tol: float, max_bisections: int = 20, check_all_grid: bool = True) -> CriticalSearch:
    """Largest c in [c_min, c_max] with ``crosses(c)`` true, by log grid + log bisection.

    Parameters
    ----------
    crosses : callable(c) -> bool
        The predicate (e.g. the baseline crosses the bridge of compliance c).
    c_min, c_max : float
        Search range, 0 < c_min < c_max, inside the allowed compliance range.
    n_grid : int
        Log-spaced grid points (>= 2), evaluated in ascending order.
    rel_tol : float
        Stop when c_fail / c_cross − 1 <= rel_tol (0 < rel_tol < 1).
    max_bisections : int
    check_all_grid : bool
        Also evaluate the grid above the first failure (reports non-monotonicity).

    Returns
    -------
    CriticalSearch
    """
    c_min, c_max = check_search_range(c_min, c_max, n_grid, rel_tol)
    evals: list[dict[str, Any]] = []

    def ev(c: float, stage: str) -> bool:
        ok = bool(crosses(c))
        evals.append({"c": c, "crossed": ok, "stage": stage})
        return ok

    out = _grid_bisection(ev, c_min, c_max, n_grid, rel_tol, max_bisections, check_all_grid)
    return CriticalSearch(evaluations=evals, **out)


def success_rate_search(success_rate: Callable[[float], float], c_min: float, c_max: float, n_grid: int,
                        rel_tol: float, threshold: float = 0.9, max_bisections: int = 20,
                        check_all_grid: bool = True) -> SuccessRateSearch:
    """Critical compliance by success rate: c passes when ``success_rate(c) >= threshold``.

    The same grid + log bisection as :func:`find_critical_compliance` (and the same
    definition, module docstring: the upper end of the passing range connected to the
    stiffest grid point); every evaluation's rate is recorded.

    Parameters
    ----------
    success_rate : callable(c) -> float
        Fraction of successful runs (e.g. crossings from perturbed starts) at compliance c,
        in [0, 1].
    c_min, c_max : float
        Search range, c_min < c_max, inside the allowed compliance range.
    n_grid : int
        Log-spaced grid points (>= 2).
    rel_tol : float
        Stop when c_fail / c_pass − 1 <= rel_tol (0 < rel_tol < 1).
    threshold : float
        Passing rate, in (0, 1].
    max_bisections : int
    check_all_grid : bool
        Evaluate the whole grid (reports islands above the first failure).

    Returns
    -------
    SuccessRateSearch

    Raises
    ------
    ValueError
        Bad range, grid, tolerance or threshold (the message names the parameter), or a
        success rate outside [0, 1].
    """
    c_min, c_max = check_search_range(c_min, c_max, n_grid, rel_tol)
    thr = float(threshold)
    if not 0.0 < thr <= 1.0:
        raise ValueError(f"threshold must lie in (0, 1], got {threshold}")
    evals: list[dict[str, Any]] = []
    rate_at: dict[float, float] = {}

    def ev(c: float, stage: str) -> bool:
        r = float(success_rate(c))
        if not 0.0 <= r <= 1.0:
            raise ValueError(f"success_rate({c:g}) must lie in [0, 1], got {r}")
        ok = r >= thr
        evals.append({"c": c, "success_rate": r, "crossed": ok, "stage": stage})
        rate_at[c] = r
        return ok

    out = _grid_bisection(ev, c_min, c_max, n_grid, rel_tol, max_bisections, check_all_grid)
    grid, ok = out["grid"], out["grid_crossed"]
    first_fail = next((i for i, o in enumerate(ok) if o is False), None)
    above = [] if first_fail is None else [c for c, o in zip(grid[first_fail + 1:], ok[first_fail + 1:]) if o]
    return SuccessRateSearch(evaluations=evals, threshold=thr, grid_success_rate=[rate_at.get(c) for c in grid],
                             passing_above=above, **out)

"""Simulate a planned gait by inverse dynamics and judge it (paper eq. 12).

:func:`simulate_plan` runs the compiled prescribed-joint simulation
(:mod:`bridgewalk_env.gait.kernels`) from the plan's initial torso state and returns the
trajectory with the inverse-dynamics torques; :func:`footstep_cost` is the paper's
objective J over one footstep plus the documented terms that keep the optimum a
human walk.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..config import check_positive
from ..human.body import HumanBody
from ..dynamics import integrator as K
from ..dynamics.body_sim import DEFAULT_DT
from ..dynamics.events import MIN_SWING_TIME, detect_heel_strikes, feet_loaded, lift_offs
from .kernels import contact_trajectory, run_prescribed
from .load import cop_backward_travel, plan_load_measures
from .spline import GaitPlan

__all__ = ["inverse_dynamics", "initial_plan", "simulate_plan", "plan_landings", "footstep_cost", "CostWeights",
           "standing_height", "SUPPORT_MIN", "normative_angle_excess", "penetration_allowance", "without_squeeze",
           "LOADED_POINT", "landing_phases"]


def inverse_dynamics(body: HumanBody, q, qd, psidd, point_forces=None) -> tuple[np.ndarray, np.ndarray]:
    """Torso accelerations and joint torques that realise joint accelerations ψ̈ (eq. 10).

    With q̈ = [a_t; ψ̈] and the mass matrix H = RᵀMR and r = Rᵀ(Q − MṘq̇) (gravity and the
    given point forces, no torques) partitioned into torso (t) and joint (ψ) rows:
    H_tt a_t = r_t − H_tψ ψ̈ (the torso moves freely) and u = H_ψt a_t + H_ψψ ψ̈ − r_ψ.

    Parameters
    ----------
    body : HumanBody
    q, qd : array_like, shape (9,)
    psidd : array_like, shape (6,)
        Wanted joint accelerations, rad/s².
    point_forces : sequence of (segment, local (2,), force (2,)), optional
        E.g. the contact forces.

    Returns
    -------
    a_t : (3,) array
        ẍ2, ÿ2, φ̈2.
    u : (6,) array
        Joint torques, N·m.
    """
    from ..human.body import _as_vector

    psidd = _as_vector("psidd", psidd, 6)
    H = body.mass_matrix(q)
    r = body.accelerations(q, qd, np.zeros(6), point_forces)  # H⁻¹ r: recover r = H q̈₀
    r = H @ r
    a_t = np.linalg.solve(H[:3, :3], r[:3] - H[:3, 3:] @ psidd)
    u = H[3:, :3] @ a_t + H[3:, 3:] @ psidd - r[3:]
    return a_t, u


#: vertical force above which a contact point counts as loaded in :func:`without_squeeze`, N,
#: on the default body (``HumanBody.default()``, 75 kg); in proportion to the weight on other
#: bodies, so that dynamically similar walkers get similar feed-forward tables (a fixed 1 N made
#: the table of a 1.3x heavier walker differ by 0.14 N m where a toe carried 0.8-1 N)
LOADED_POINT = 1.0


@lru_cache(maxsize=1)
def _default_weight() -> float:
    """The default body's weight, N (read once)."""
    return HumanBody.default().weight


def without_squeeze(body: HumanBody, q, grf, u) -> tuple[np.ndarray, np.ndarray]:
    """Joint torques of an inverse-dynamics run with the feet's double-support squeeze removed.

    Under inverse dynamics (rigid, prescribed joints) the two planted feet push against each
    other through their pads: antisymmetric horizontal forces that move no torso but need
    opposed hip torques (the q7 normal plan: its table spanned −233…163 N m at the hip), which
    a closed loop that lifts the trailing foot a little early leaves unopposed (q7: −220 N m
    spikes at the stance hip). Here, wherever
    both feet carry load, the loaded points' forces are shared out again: the horizontal
    total in proportion to each point's vertical force (every point's force then points
    along the resultant: no internal force between the feet), then the least correction
    (least squares over the loaded points' x and y forces) that gives back the torso rows of
    the generalised force exactly — the total force and its moment about the torso, which the
    pads' height differences (up to ~2 cm of pad compression under a loaded toe: ~4 N m)
    would otherwise change. So the torso's accelerations stay, and the joint torques change by
    Δu = −(Σ_c J_cᵀ Δf_c)_ψ (eq. 10: u = H_ψt a_t + H_ψψ ψ̈ − r_ψ, the contact forces in r).
    Single support is left exactly as it is (forces within one foot change no joint torque).

    Parameters
    ----------
    body : HumanBody
    q : (n, 9) array
        Configurations of the samples.
    grf : (n, 4, 2) array
        Force of the ground on heel_r, toe_r, heel_l, toe_l (x, y), N.
    u : (n, 6) array
        The run's joint torques, N·m.

    Returns
    -------
    u : (n, 6) array
        The torques without the squeeze.
    grf : (n, 4, 2) array
        The point forces they belong to, N.
    """
    q, grf, u = np.asarray(q, dtype=float), np.asarray(grf, dtype=float), np.asarray(u, dtype=float)
    out, f_out = u.copy(), grf.copy()
    loaded = grf[:, :, 1] > LOADED_POINT * (body.weight / _default_weight())
    both = (loaded[:, 0] | loaded[:, 1]) & (loaded[:, 2] | loaded[:, 3])
    rows = np.flatnonzero(both)
    jacobians = body.contact_point_jacobians_many(q[rows])  # (m, 4, 2, 9), one compiled call
    for i, jac_i in zip(rows, jacobians):
        on = np.flatnonzero(loaded[i])
        jac = jac_i[on]  # (L, 2, 9)
        fy = grf[i, on, 1]
        target = np.zeros((on.size, 2))
        target[:, 0] = fy / fy.sum() * grf[i, :, 0].sum() - grf[i, on, 0]
        # least change from the target that keeps the torso rows: A d = 0, A = torso rows of Jᵀ
        A = jac[:, :, :3].reshape(-1, 3).T  # (3, 2L): d ordered (x0, y0, x1, y1, ...)
        d = target.ravel()
        d = d - A.T @ np.linalg.solve(A @ A.T, A @ d)
        df = d.reshape(-1, 2)
        f_out[i, on] += df
        out[i] -= np.einsum("lk,lkj->j", df, jac)[3:]
    return out, f_out


def standing_height(body: HumanBody, plan: GaitPlan, t: float = 0.0, penetration: float = 1e-3) -> float:
    """y2 that puts the lowest contact point ``penetration`` below the ground at plan time t."""
    psi, _, _ = plan.evaluate(t)
    q = np.r_[0.0, 0.0, plan.torso[1], psi]
    pos, _ = body.contact_point_states(q, np.zeros(9))
    return float(-pos[:, 1].min() - penetration)


def initial_plan(name: str, body: HumanBody, path: str | Path | None = None) -> GaitPlan:
    """The initial supporting points of a gait (kinematic template of observed walking,
    ``configs/gait/<name>.yaml``; see :mod:`bridgewalk_env.gait.template`)."""
    from .template import template_plan

    return template_plan(name, body, path)


def simulate_plan(plan: GaitPlan, body: HumanBody, n_steps: float = 1.0, dt: float = DEFAULT_DT,
                  t0: float = 0.0) -> dict[str, np.ndarray]:
    """Simulate the planned joint motion with a free torso (inverse dynamics).

    Parameters
    ----------
    plan : GaitPlan
    body : HumanBody
    n_steps : float
        Footsteps to simulate (may be fractional).
    dt : float
        Physics substep, s.
    t0 : float
        Plan time at the start (the torso starts from ``plan.torso`` in any case).

    Returns
    -------
    dict with ``t (n+1,)``, ``q, qd (n+1, 9)``, ``u (n, 6)`` inverse-dynamics torques,
    ``grf (n, 4, 2)`` contact force per point, ``status`` (int, 0 = OK).
    """
    check_positive("dt", dt)
    n = int(round(check_positive("n_steps", n_steps) * plan.step_time / dt))
    breaks, coefs = plan.kernel_arrays()
    q = np.zeros(9)
    qd = np.zeros(9)
    q[1], q[2] = plan.torso[0], plan.torso[1]
    qd[:3] = plan.torso[2:]
    qo, qdo = np.zeros((n + 1, 9)), np.zeros((n + 1, 9))
    uo, go = np.zeros((n, 6)), np.zeros((n, 4, 2))
    status = run_prescribed(q, qd, t0, n, dt, breaks, coefs, plan.step_time, body.tree, K.new_workspace(),
                            qo, qdo, uo, go)
    return {"t": t0 + dt * np.arange(n + 1), "q": qo, "qd": qdo, "u": uo, "grf": go, "status": status}


def plan_landings(plan: GaitPlan, body: HumanBody, dt: float = DEFAULT_DT) -> tuple[float, ...]:
    """Stride phases at which the right foot lands when the plan is walked by inverse dynamics.

    The baseline's phase reset jumps its clock to ``plan.touchdowns`` when a foot lands,
    so they must be where the plan really lands; the optimiser moves landings away from
    the template's. A landing is the simulator's heel-strike rule
    (:func:`~bridgewalk_env.dynamics.events.detect_heel_strikes`: the right foot's
    vertical load rising through 5 % of body weight after at least 0.1 s unloaded, so a
    contact bounce is not a landing). Each stride phase is taken the first time the plan
    lands there: over the first stride from the plan's start (the plan is periodic only
    to J, so later strides land a little apart: normal 0.978 in the first stride, 0.990
    in the second), and from the second stride for a landing the first
    cannot show — both feet count as down when the walk starts, so a foot that lands
    within 0.1 s of the start (legs-together: the joining foot at phase ≈ 0) is not
    seen landing there.

    Returns
    -------
    tuple of float, ascending stride phases in [0, 1)

    Raises
    ------
    FloatingPointError
        The plan diverges under inverse dynamics.
    """
    sim = simulate_plan(plan, body, 4.0, dt)
    if sim["status"] != 0:
        raise FloatingPointError(f"the plan {plan.name!r} diverged under inverse dynamics")
    t = sim["t"][:-1]  # a landing at the start of the substep whose force first carries load
    feet = sim["grf"].reshape(-1, 2, 2, 2).sum(axis=2)  # (n, foot, Fx/Fy): heel + toe
    index, foot = detect_heel_strikes(t, feet, body.weight)
    return landing_phases(t[index[foot == 0]], plan.period)


def landing_phases(times, period: float, same: float = 0.05) -> tuple[float, ...]:
    """Stride phases of a foot's landings at ``times`` (s) of a walk started at phase 0.

    Each phase the first time the foot lands there, over the first two strides: a landing
    within ``same`` of a stride (circularly) of one already taken is the same landing of a
    later stride. A plan walked a little faster than its period under inverse dynamics lands
    twice in its second stride's window (a 2.0-Hz family anchor of 2026-12-18: at 1.0067 and
    1.989 strides, none in the first); both are one touchdown, not two.

    Parameters
    ----------
    times : (k,) array
        Landing times, s, ascending.
    period : float
        Stride period, s.
    same : float
        Phases closer than this (fraction of a stride) are the same landing.
    """
    kept: list[float] = []
    for s in sorted(float(x) for x in times):
        if s >= 2.0 * period:
            break
        phase = (s / period) % 1.0
        if not any(abs((phase - k + 0.5) % 1.0 - 0.5) < same for k in kept):
            kept.append(phase)
    return tuple(sorted(kept))


@dataclass(frozen=True)
class CostWeights:
    """Weights of the footstep objective.

    ``c`` is the paper's gain in eq. 12. The other terms are ours, added because eq. 12
    alone is indifferent to them and the optimum must still be a human walk:
    ``step_length`` (m⁻¹) on the footstep length error, ``slip`` (m⁻¹) on how far the
    loaded foot points slide over the judged footsteps (summed: it doubles with two),
    ``torque`` on the RMS joint torque per body weight·leg length (effort; keeps the
    optimum gentle), ``penetration`` (m⁻¹) on the deepest
    contact penetration beyond :func:`penetration_allowance` (a foot driven through the
    ground), ``joint_limit``
    (rad⁻¹) on the largest excursion past the body's range of motion, ``flight`` on the
    fraction of the judged time with no foot loaded (walking has none: a walker that hops),
    ``impact`` (per body weight) on the total vertical ground force above 1.5 body
    weights (walking peaks at ≈ 1.1-1.3; Winter), ``support`` (per body weight) on the
    10-ms mean vertical ground force falling below ``SUPPORT_MIN`` (walking has double
    support: the trailing foot carries load until the leading heel has landed; the
    ``flight`` term alone let the plan unload both feet for a few ms before heel strike).
    ``swings`` on each lift-off per foot missing or extra against the gait's template
    (legs-together: two per stride — the joining foot must touch down beside the other
    before it leads; without the term the optimiser merged the two swings into one
    long swing past the stance foot, a normal walk). ``footsteps`` is how many
    footsteps from the plan's start are judged (not a weight). ``normative`` (rad⁻¹) on
    how far the right leg's joint extremes lie outside the bands of walking
    (``NORMATIVE_DEG``: each joint's smallest and largest angle over the judged
    footsteps; summed over joints; the range of motion of ``joint_limit`` is wider).
    ``torso_range`` (rad⁻¹) on the torso pitch range, squared (eq. 12 has it linear with
    weight 1: a plan that rocks the torso ±4° walks under inverse dynamics, but a
    baseline holding the torso upright swings the legs 4° off the plan and trips the
    swing foot; the legs-together baseline holds the plan's pitch instead,
    ``BalanceGains.plan_torso``). ``clearance`` (m⁻¹) on how far a swinging foot's lowest point dips
    below ``CLEARANCE_MIN`` over the middle of its swing (summed over the swings; a foot
    skimming the ground at 1 cm lands early at the first error). ``swings``,
    ``normative``, ``torso_range`` and ``clearance`` are 0 by default (the shipped plans
    record the weights they were optimised with).

    **The load of a person** (:func:`bridgewalk_env.gait.load.plan_load_measures` over the
    judged footsteps, 10-ms means; all 0 by default): ``stance`` on the stance fraction's
    deviation from people's, ``double_support`` on the double-support fraction's (both
    from ``gait.normative``: Fukuchi 2018, 0.603 and 0.204 of the stride), ``ripple`` on
    the local maxima beyond two per stance, ``dlf`` on DLF2–DLF4 above ``DLF_MAX`` (0.07),
    ``bob`` (m⁻¹) on the torso's range per footstep outside 3–5 cm, ``bob_bumps`` on its
    maxima per footstep beyond one. ``grf_shape`` (per body weight) on the RMS difference
    between each complete stance's vertical force over % stance and people's mean
    (Gutenberg 2021): it holds the M-shape, the peaks, the trough and the ripple at once
    and, unlike ``ripple``'s count, changes smoothly with the plan. ``grf_ap`` (per body
    weight) the same for the horizontal force against people's (Fukuchi 2018, + forward):
    in double support the two feet must not push against each other (the legs' hip torques
    can squeeze the ground with ±0.5 BW that the vertical force does not show, and the
    baseline, limited to 250 N m, cannot give it). ``angles`` on how far
    the plan's right-leg joint angles over the stride (0 % = its first planned touchdown,
    ``GaitPlan.touchdowns[0]``) lie outside people's mean ± 1 SD (Fukuchi 2018), in SDs:
    the RMS over the stride and the three joints of max(0, |ψ − mean| / SD − 1) (a band of
    ± 1 SD leaves a margin inside the ± 2 SD band the walk is judged against).
    ``rolling`` (m⁻¹) on how far the loaded feet's centres of pressure move backwards per
    footstep (:func:`bridgewalk_env.gait.load.cop_backward_travel`; a person's rolls from
    heel to toe, a foot rocking heel ↔ toe inside a stance does not, and each reversal is
    a hump in its force). Judge whole strides (``footsteps`` even).
    """

    c: float = 10.0
    step_length: float = 20.0
    slip: float = 20.0
    torque: float = 0.5
    penetration: float = 100.0
    joint_limit: float = 100.0
    flight: float = 10.0
    impact: float = 3.0
    support: float = 3.0
    swings: float = 0.0
    normative: float = 0.0
    torso_range: float = 0.0
    clearance: float = 0.0
    stance: float = 0.0
    double_support: float = 0.0
    ripple: float = 0.0
    dlf: float = 0.0
    bob: float = 0.0
    bob_bumps: float = 0.0
    grf_shape: float = 0.0
    grf_ap: float = 0.0
    angles: float = 0.0
    rolling: float = 0.0
    footsteps: int = 2

    def __post_init__(self) -> None:
        if not 1 <= self.footsteps <= 10:
            raise ValueError(f"footsteps must lie in [1, 10], got {self.footsteps}")


@lru_cache(maxsize=None)
def _template_swings(name: str) -> int | None:
    """Swings per leg per stride of gait ``name``'s template (None: not a known gait)."""
    from .library import GAITS
    from .template import load_template

    return len(load_template(name)[0].swings) if name in GAITS else None


def _swing_count_error(name: str, grf: np.ndarray, weight: float, footsteps: int) -> float:
    """Lift-offs per foot missing or extra over the judged footsteps against the gait's
    template (0 for a plan of no known gait). A foot is loaded above the simulator's
    heel-strike threshold (:data:`~bridgewalk_env.dynamics.events.LOAD_FRACTION`); a bounce
    after a landing is an extra lift-off."""
    swings = _template_swings(name)
    if swings is None:
        return 0.0
    expected = swings * footsteps / 2.0
    slack = 0.5 * (footsteps % 2)  # an odd count of footsteps ends mid-stride
    return float(sum(max(0.0, abs(n - expected) - slack) for n in lift_offs(feet_loaded(grf, weight))))


#: bands of the extremes of the joint angles of walking, deg: per joint (hip, knee, ankle)
#: ((lowest min, highest min), (lowest max, highest max)). DATA.md (Perry, Winter): hip
#: extends ≈ 10° at toe-off and flexes ≈ 20-30° in late swing; the knee flexes 60-70° in
#: swing and nearly straightens at heel strike; the ankle dorsiflexes ≈ 10° in late stance
#: and plantarflexes 15-25° after toe-off; each band a few degrees inside the normative
#: ranges that tests/gait checks
NORMATIVE_DEG = (((-20.0, -5.0), (18.0, 35.0)), ((-75.0, -55.0), (-30.0, 0.0)), ((-30.0, -8.0), (5.0, 20.0)))

#: lowest height of a swinging foot's contact points over the middle of the swing
#: (``CLEARANCE_WINDOW`` of its duration) below which ``clearance`` counts, m (human
#: minimum toe clearance in swing ≈ 1-2 cm; Winter)
CLEARANCE_MIN = 0.02
CLEARANCE_WINDOW = (0.2, 0.8)


def _clearance_deficit(pos: np.ndarray, grf: np.ndarray, weight: float, dt: float) -> float:
    """Sum over the swings (unloaded at least ``MIN_SWING_TIME``, begun and ended inside the
    record) of max(0, CLEARANCE_MIN − lowest contact point of the foot over the middle of
    the swing), m. ``pos`` (n, 4, 2) contact point positions, ``grf`` (n − 1, 4, 2)."""
    total = 0.0
    both = feet_loaded(grf, weight)
    for loaded, foot in zip(both.T, (slice(0, 2), slice(2, 4))):
        edges = np.flatnonzero(np.diff(loaded.astype(np.int8)))  # k: loaded changes after k
        for a, b in zip(edges[:-1], edges[1:]):
            if loaded[a] and not loaded[a + 1] and (b - a) * dt >= MIN_SWING_TIME:  # a swing a+1..b
                lo, hi = (int(a + 1 + f * (b - a)) for f in CLEARANCE_WINDOW)
                lowest = float(pos[lo:hi + 1, foot, 1].min())
                total += max(0.0, CLEARANCE_MIN - lowest)
    return total


def penetration_allowance(body: HumanBody) -> float:
    """Deepest contact penetration the cost lets pass, m: 1 cm, or 1.25 × one contact point's
    static deflection under body weight if deeper (a heel strike puts ≈ 1.2 BW on the heel
    point alone). The paper's 10⁵ N/m deflects 7.4 mm under BW (1 cm holds); the heel pad's
    4·10⁴ N/m 1.8 cm (2.3 cm allowed)."""
    return max(0.01, 1.25 * body.weight / body.config.contact.stiffness)


#: 10-ms mean total vertical ground force (body weights) below which ``support`` counts
SUPPORT_MIN = 0.3


FAIL_COST = 1e6  # a diverged or fallen footstep: large and finite, so DE keeps going


LOAD_TERMS = ("stance", "double_support", "ripple", "dlf", "bob", "bob_bumps", "grf_shape", "grf_ap", "angles",
              "rolling")


def normative_angle_excess(plan: GaitPlan) -> float:
    """RMS over the stride (the normative percentages) and the right leg's three joints of
    max(0, |ψ − mean| / SD − 1): how far the plan's angles lie outside people's mean ± 1 SD,
    in SDs (0 % of the stride = ``plan.touchdowns[0]``; Fukuchi 2018 via
    :func:`bridgewalk_env.gait.normative.load_normative`)."""
    from .normative import load_normative

    nm = load_normative()
    t = (plan.touchdowns[0] + nm.cycle_percent / 100.0) * plan.period
    psi = np.degrees(plan.evaluate(t)[0][:, :3])
    z = np.maximum(0.0, np.abs(psi - nm.angle_mean) / nm.angle_sd - 1.0)
    return float(np.sqrt(np.mean(z**2)))


def _load_terms(plan: GaitPlan, body: HumanBody, weights: CostWeights, sim: dict, pos: np.ndarray) -> dict[str, float]:
    """The load-of-a-person terms of J (:class:`CostWeights`); all 0.0 without their weights."""
    if not any(getattr(weights, k) > 0 for k in LOAD_TERMS):
        return dict.fromkeys(LOAD_TERMS, 0.0)
    from .normative import load_normative

    nm = load_normative()
    m = plan_load_measures(sim["t"], sim["q"], sim["grf"], body.weight, plan.step_time, weights.footsteps,
                           reference=(nm.stance_percent, nm.force_mean),
                           reference_ap=(nm.fx_stance_percent, nm.fx_mean))
    timing = nm.timing
    return {
        "stance": (weights.stance * (m["stance_fraction"] - timing["stance_fraction"]["mean"])) ** 2,
        "double_support": (weights.double_support
                           * (m["double_support"] - timing["double_support_total_fraction"]["mean"])) ** 2,
        "ripple": (weights.ripple * m["extra_maxima"]) ** 2,
        "dlf": (weights.dlf * m["dlf_excess"]) ** 2,
        "bob": (weights.bob * m["bob_deviation"]) ** 2,
        "bob_bumps": (weights.bob_bumps * m["extra_bumps"]) ** 2,
        "grf_shape": (weights.grf_shape * m["force_deviation"]) ** 2,
        "grf_ap": (weights.grf_ap * m["ap_deviation"]) ** 2,
        "angles": (weights.angles * normative_angle_excess(plan)) ** 2 if weights.angles > 0 else 0.0,
        "rolling": (weights.rolling * cop_backward_travel(sim["t"], pos, sim["grf"], body.weight, plan.step_time,
                                                          weights.footsteps)) ** 2 if weights.rolling > 0 else 0.0,
    }


def footstep_cost(plan: GaitPlan, body: HumanBody, weights: CostWeights = CostWeights(),
                  dt: float = DEFAULT_DT, details: bool = False):
    """The footstep objective: eq. 12 plus the documented extra terms of :class:`CostWeights`.

    J = (cΔy2)² + (cΔẏ2)² + (cΔẋ2)² + (cΔφ2)² + (cΔφ̇2)² + (max φ2 − min φ2) + extras,
    with Δ the end-minus-start mismatch of the torso state over one footstep (the
    joints are periodic by construction; x2 advances by the step length). Over
    ``weights.footsteps`` > 1 footsteps each squared mismatch is the mean over the
    footsteps and the other terms cover them all: the mirrored footsteps after the first
    are what the baseline walks, and a plan periodic only to J ≈ 0.3 can land harder and
    unload earlier in them than in the first.

    Returns
    -------
    float, or (float, dict of the terms) with ``details``.
    """
    sim = simulate_plan(plan, body, float(weights.footsteps), dt)
    q, qd = sim["q"], sim["qd"]
    if sim["status"] != 0 or not np.all(np.isfinite(q)):
        return (FAIL_COST, {"failed": True}) if details else FAIL_COST
    c = weights.c
    ends = [int(round(i * plan.step_time / dt)) for i in range(weights.footsteps + 1)]
    dq, dqd = np.diff(q[ends], axis=0), np.diff(qd[ends], axis=0)  # (footsteps, 9) end-minus-start
    d, d2, dd2 = dq.mean(axis=0), (dq**2).mean(axis=0), (dqd**2).mean(axis=0)  # means over the footsteps
    terms = {
        "y2": c**2 * d2[1], "y2_dot": c**2 * dd2[1], "x2_dot": c**2 * dd2[0],
        "phi2": c**2 * d2[2], "phi2_dot": c**2 * dd2[2], "phi2_range": float(np.ptp(q[:, 2])),
    }
    # the extras
    step = d[0]
    terms["step_length"] = (weights.step_length * (step - plan.step_length)) ** 2
    pos = np.empty((len(q), 4, 2))
    vel = np.empty((len(q), 4, 2))
    contact_trajectory(q, qd, body.tree, K.new_workspace(), pos, vel)
    loaded = sim["grf"][:, :, 1] > 0.1 * body.weight  # (n, 4), per substep
    pos_slip = float((np.abs(vel[:-1, :, 0]) * loaded).sum() * dt)
    deepest = float(-pos[:, :, 1].min())
    terms["slip"] = (weights.slip * pos_slip) ** 2
    terms["penetration"] = (weights.penetration * max(0.0, deepest - penetration_allowance(body))) ** 2
    vertical = sim["grf"][:, :, 1].sum(axis=1) / body.weight
    terms["flight"] = (weights.flight * float(np.mean(vertical < 0.05))) ** 2
    terms["impact"] = (weights.impact * max(0.0, float(vertical.max()) - 1.5)) ** 2
    window = max(1, int(round(0.01 / dt)))
    mean10 = np.convolve(vertical, np.ones(window) / window, mode="valid")
    terms["support"] = (weights.support * max(0.0, SUPPORT_MIN - float(mean10.min()))) ** 2
    terms["swings"] = (weights.swings * _swing_count_error(plan.name, sim["grf"], body.weight, weights.footsteps)) ** 2
    limits = np.array(body.config.joint_limits_deg.radians())
    beyond = np.maximum(q[:, 3:] - limits[:, 1], limits[:, 0] - q[:, 3:]).max()
    terms["joint_limit"] = (weights.joint_limit * max(0.0, float(beyond))) ** 2
    bands = np.radians(NORMATIVE_DEG)  # (joint, min/max, low/high)
    extremes = np.stack([q[:, 3:6].min(axis=0), q[:, 3:6].max(axis=0)], axis=1)  # (joint, min/max)
    outside = np.maximum(0.0, np.maximum(bands[..., 0] - extremes, extremes - bands[..., 1])).sum()
    terms["normative"] = (weights.normative * float(outside)) ** 2
    terms["torso_range"] = (weights.torso_range * float(np.ptp(q[:, 2]))) ** 2
    terms["clearance"] = (weights.clearance * _clearance_deficit(pos, sim["grf"], body.weight, dt)) ** 2
    u_rms = np.sqrt(np.mean(sim["u"] ** 2))
    terms["torque"] = weights.torque * u_rms / (body.weight * body.config.leg_length)
    terms.update(_load_terms(plan, body, weights, sim, pos))
    total = float(sum(terms.values()))
    fell = abs(q[:, 2]).max() > np.pi / 4
    if fell or not np.isfinite(total):
        total = FAIL_COST
    if details:
        terms.update(step=float(step), slip_m=pos_slip, deepest_m=deepest, u_rms=float(u_rms), failed=fell)
        return total, terms
    return total

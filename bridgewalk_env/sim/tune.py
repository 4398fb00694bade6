"""Tune the baseline's gains by differential evolution: the best eq. 13 controller we can make.

The agents are judged against the baseline, so its gains are not hand-picked: they
maximise robustness on rigid ground — the fraction of seeded, perturbed starts that
walk ``n_steps`` — with the footstep length kept at the plan's. Torque limits stay
fixed (they are the human's, not a tuning knob).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

import numpy as np
from scipy.optimize import differential_evolution

from ..control.baseline import BalanceGains, BaselineGains, JointGains

__all__ = ["GAIN_NAMES", "GAIN_BOUNDS", "gains_from_vector", "vector_from_gains", "robustness", "tune_baseline",
           "load_factor"]

GAIN_NAMES = ("kp_hip", "kp_knee", "kp_ankle", "kd_hip", "kd_knee", "kd_ankle",
              "torso_kp", "torso_kd", "swing_velocity_gain")
#: search box: N m/rad, N m s/rad, N m/rad, N m s/rad, rad/(m/s); the knee's damping from 2
#: N m s/rad (the shipped normal gains' compliant, lightly damped knee: Kd 4.9, tuned in
#: kd_knee 2-40 by tools/walker_load/tune_bounded.py)
GAIN_BOUNDS = ((100, 4000), (100, 4000), (50, 2000), (5, 120), (2, 120), (2, 60),
               (0, 1500), (0, 150), (0, 0.6))


def gains_from_vector(x, template: BaselineGains) -> BaselineGains:
    """Baseline gains from the vector of ``GAIN_NAMES`` (limits from ``template``)."""
    x = [float(v) for v in x]
    return replace(template, kp=JointGains(*x[0:3]), kd=JointGains(*x[3:6]),
                   balance=BalanceGains(x[6], x[7], x[8], template.balance.plan_torso,
                                        template.balance.double_support_lead))


def vector_from_gains(gains: BaselineGains) -> list[float]:
    """The vector of ``GAIN_NAMES`` of ``gains`` (inverse of :func:`gains_from_vector`)."""
    b = gains.balance
    return [gains.kp.hip, gains.kp.knee, gains.kp.ankle, gains.kd.hip, gains.kd.knee, gains.kd.ankle,
            b.torso_kp, b.torso_kd, b.swing_velocity_gain]


#: vertical ground force (body weights, control-step means) above which landings count as stamping
SOFT_LANDING = 1.5
#: ... and this far above it the soft-landing factor is 0, body weights
SOFT_LANDING_SPAN = 0.5
#: relative error of the walking speed (against the plan's) at which the speed factor is 0
SPEED_SPAN = 0.3
#: lowest vertical ground force (body weights, control-step means) at which the support
#: factor is 1 (it falls linearly to 0 at no load: walking keeps a foot loaded, double
#: support carries the body from one leg to the other); the optimiser's own threshold is
#: ``gait.inverse_dynamics.SUPPORT_MIN``
SUPPORT_FULL = 0.25
#: the first part of each walk the force factors ignore (the start from rest), s
SETTLE_TIME = 0.5


def load_factor(sim, trajectory, graded: bool = False) -> float:
    """1 when the walk loads the ground like a person (every deficit of
    :func:`bridgewalk_env.gait.load.person_deficits` zero, after the first 4 footsteps),
    falling with their sum as the other factors do (1 − d, or exp(−3 d) ``graded``); 0 for
    a record too short to judge."""
    from ..gait.load import gait_load, person_deficits
    from ..gait.normative import load_normative

    try:
        rep = gait_load(trajectory["t"], trajectory["q"], trajectory["grf"], sim.body.weight,
                        normative=load_normative(), strikes_per_footstep=sim.strikes_per_footstep)
    except ValueError:
        return 0.0
    d = float(sum(person_deficits(rep).values()))
    return float(np.exp(-3.0 * d)) if graded else max(0.0, 1.0 - d)


def robustness(sim, seeds, n_steps: int, graded: bool = False, load: bool = False) -> float:
    """Score in [0, 1]: mean fraction of ``n_steps`` walked over starts (None = nominal),
    times a factor for the footstep length (1 at the plan's, 0 at ±30 % off), one for the
    speed (1 at the plan's, 0 at ±``SPEED_SPAN`` off), one for soft landings (1 while
    the vertical ground force stays below ``SOFT_LANDING`` body weights, 0 at
    ``SOFT_LANDING_SPAN`` above it: walking heel strikes peak at ≈ 1.2-1.5) and one for
    support (1 while it stays above ``SUPPORT_FULL``, 0 when no foot is loaded); forces
    after the first ``SETTLE_TIME``.

    Each factor is 1 − d for its deficit d (0 at the ideal, 1 at the span), clipped at 0.
    With ``graded`` it is exp(−3 d) instead: never 0, so a walker that misses one
    criterion still ranks above one that falls, and the search has a slope to climb
    from gains that walk a new plan badly (with the clipped factors every candidate
    scored 0 for a re-optimised legs-together plan and the search went nowhere; graded,
    an earlier plan climbed 0 → 0.23 in three rounds, the shipped one reached 0.73: docs/gait.md).

    With ``load`` the nominal start's walk is also multiplied by :func:`load_factor` (the
    load of a person: stance, double support, the per-foot M-shape, DLFs, torso bob, joint
    angles against their bands), so the tuned closed loop keeps the plan's load shape.
    """
    factor = (lambda d: float(np.exp(-3.0 * d))) if graded else (lambda d: max(0.0, 1.0 - d))
    scores = []
    for seed in seeds:
        sim.reset(seed=seed, perturb=seed is not None)
        out = sim.run(n_steps, record=True)
        frac = min(out["steps_completed"], n_steps) / n_steps
        if out["step_length_mean"] is not None:
            err = abs(out["step_length_mean"] - sim.plan.step_length) / sim.plan.step_length
            frac *= factor(err / 0.3)
        plan_speed = sim.plan.step_length / sim.plan.step_time
        frac *= factor(abs(out["speed"] - plan_speed) / plan_speed / SPEED_SPAN)
        grf = out["trajectory"]["grf"]
        settle = int(round(SETTLE_TIME / sim.ctrl_dt))
        if len(grf) > settle:
            vertical = grf[settle:, :, 1].sum(axis=1) / sim.body.weight
            frac *= factor(max(0.0, float(vertical.max()) - SOFT_LANDING) / SOFT_LANDING_SPAN)
            frac *= factor(1.0 - min(1.0, max(0.0, float(vertical.min())) / SUPPORT_FULL))
        if load and seed is None:
            frac *= load_factor(sim, out["trajectory"], graded)
        scores.append(frac)
    return float(np.mean(scores))


class _Objective:
    def __init__(self, gait: str, template: BaselineGains, seeds, n_steps: int, graded: bool = False,
                 load: bool = False):
        self.gait, self.template, self.seeds, self.n_steps, self.graded = gait, template, seeds, n_steps, graded
        self.load = load
        self._sim = None

    def __call__(self, x) -> float:
        from .simulator import WalkSimulator

        gains = gains_from_vector(x, self.template)
        if self._sim is None:
            self._sim = WalkSimulator(self.gait, gains=gains)
        sim = self._sim
        sim.gains = gains
        sim.gain_array = gains.kernel_array(sim.speed)
        return -robustness(sim, self.seeds, self.n_steps, self.graded, self.load)


def tune_baseline(gait: str, template: BaselineGains, x0=None, seeds=(None, 0, 1, 2, 3, 4, 5), n_steps: int = 20,
                  maxiter: int = 15, popsize: int = 6, seed: int = 0, workers: int | Callable = 1,
                  callback=None, graded: bool = False, load: bool = False) -> tuple[BaselineGains, float, dict]:
    """Differential evolution over ``GAIN_NAMES`` maximising :func:`robustness` (``graded``
    and ``load`` as there); returns (gains, robustness, scipy result info)."""
    objective = _Objective(gait, template, tuple(seeds), n_steps, graded, load)
    res = differential_evolution(objective, GAIN_BOUNDS, maxiter=maxiter, popsize=popsize, seed=seed, x0=x0,
                                 polish=False, init="latinhypercube", workers=workers,
                                 updating="deferred" if workers != 1 else "immediate", callback=callback, tol=1e-3)
    gains = gains_from_vector(res.x, template)
    return gains, -float(res.fun), {"nfev": int(res.nfev), "nit": int(res.nit), "x": res.x.tolist()}

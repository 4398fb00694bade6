"""Optimise the supporting points of a footstep (paper eq. 12) by differential evolution.

The paper used Price & Storn's differential evolution; this is
``scipy.optimize.differential_evolution``: seeded, bounded around the initial guess
(the kinematic template), with ``workers`` a number of local processes or any
map-like callable (``multiprocessing.Pool().map``, Ray's ``Pool().map``), so the same
code runs on a laptop or a cluster. Progress is shown per generation; the result is a
versioned gait file (see :mod:`bridgewalk_env.gait.data`).

DE explores the box but does not polish: from a good start (a previous round's plan)
its trials, each a difference of two members added to most coordinates, are all worse,
and rounds of 60 generations returned their start (walker-load branch, p15). With
``DESettings.polish`` the best point is then polished by Powell's method
(``scipy.optimize.minimize``, bounded to the same box): one coordinate direction at a
time, serial, about 35 ms per J evaluation for the normal gait — the normal plan p13
went from J 3.29 to 1.25 (with ``grf_ap`` 10) in 6000 evaluations, 200 s, where DE found
nothing. ``maxiter`` 0 skips DE and polishes the start.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, replace
from typing import Any, Callable

import numpy as np
from scipy.optimize import differential_evolution, minimize

from .._version import __version__
from ..human.body import HumanBody
from .inverse_dynamics import FAIL_COST, CostWeights, footstep_cost, initial_plan, plan_landings
from .library import foot_model
from .spline import GaitPlan

__all__ = ["DESettings", "optimize_gait", "parameter_bounds"]


@dataclass(frozen=True)
class DESettings:
    """Differential-evolution settings (scipy names).

    ``joint_range_deg`` is the half-width of the box around each initial supporting
    point; the torso state has its own ranges (``torso_ranges``: y2 m, φ2 rad, ẋ2 m/s,
    ẏ2 m/s, φ̇2 rad/s). ``polish``: J evaluations of the bounded Powell polish after DE (0:
    none); ``maxiter`` 0: no DE (polish the start alone).
    """

    maxiter: int = 60
    popsize: int = 8
    mutation: tuple[float, float] = (0.5, 0.9)
    recombination: float = 0.8
    tol: float = 1e-6
    seed: int = 1
    joint_range_deg: float = 6.0
    torso_ranges: tuple[float, float, float, float, float] = (0.02, 0.05, 0.15, 0.15, 0.3)
    polish: int = 0

    def __post_init__(self) -> None:
        if self.maxiter < 0 or self.popsize < 2:
            raise ValueError(f"maxiter must be >= 0 and popsize >= 2, got {self.maxiter}, {self.popsize}")
        if self.polish < 0:
            raise ValueError(f"polish must be >= 0 J evaluations, got {self.polish}")
        if self.maxiter == 0 and self.polish == 0:
            raise ValueError("maxiter 0 (no DE) needs polish > 0 (else nothing is optimised)")
        if not 0 < self.joint_range_deg <= 30:
            raise ValueError(f"joint_range_deg must lie in (0, 30], got {self.joint_range_deg}")
        if not 0 < self.recombination <= 1:
            raise ValueError(f"recombination must lie in (0, 1], got {self.recombination}")


def parameter_bounds(plan: GaitPlan, settings: DESettings) -> list[tuple[float, float]]:
    """Box bounds of the optimisation vector (:attr:`GaitPlan.parameters`) around ``plan``."""
    x0 = plan.parameters
    half = np.r_[np.full(plan.points.size, np.radians(settings.joint_range_deg)), settings.torso_ranges]
    return list(zip(x0 - half, x0 + half))


class _Objective:
    """Picklable J(x) for process pools."""

    def __init__(self, plan: GaitPlan, body: HumanBody, weights: CostWeights):
        self.plan, self.body, self.weights = plan, body, weights

    def __call__(self, x: np.ndarray) -> float:
        try:
            return footstep_cost(self.plan.with_parameters(x), self.body, self.weights)
        except (ValueError, FloatingPointError, np.linalg.LinAlgError):
            return FAIL_COST  # a plan the model refuses: large and finite, the search goes on


def optimize_gait(name: str, body: HumanBody | None = None, settings: DESettings = DESettings(),
                  weights: CostWeights = CostWeights(), workers: int | Callable = 1,
                  progress: bool = True, start: GaitPlan | None = None,
                  previous: dict[str, Any] | None = None) -> tuple[GaitPlan, dict[str, Any]]:
    """Optimise gait ``name`` ('normal' or 'legs-together').

    Parameters
    ----------
    name : str
    body : HumanBody, optional (default: the default body)
    settings : DESettings
    weights : CostWeights
    workers : int or map-like callable
        As ``scipy.optimize.differential_evolution``: -1 all cores, or e.g. ``pool.map``.
    progress : bool
        Show a progress bar over generations.
    start : GaitPlan, optional
        Continue from this plan (bounds centred on it) instead of the initial guess; J of
        the initial guess is still what ``J_initial`` reports.
    previous : dict, optional
        The record of the run ``start`` came from; kept under ``"previous_rounds"``.

    Returns
    -------
    plan : GaitPlan
        The optimised plan; its ``touchdowns`` are where it lands under inverse dynamics
        (:func:`~bridgewalk_env.gait.inverse_dynamics.plan_landings`).
    record : dict
        J before (of the template: ``J_initial``; of ``start``: ``J_start``) and after
        (with its terms), settings, seed, weights, evaluations, wall time, package
        version, ``warnings``.
    """
    body = body or HumanBody.default()
    guess = initial_plan(name, body)
    j0, terms0 = footstep_cost(guess, body, weights, details=True)
    plan0 = guess if start is None else start
    objective = _Objective(plan0, body, weights)
    bar = None
    if progress and settings.maxiter > 0:
        from tqdm.auto import tqdm

        bar = tqdm(total=settings.maxiter, desc=f"DE {name}", unit="gen")
    best = {"J": j0}

    def callback(intermediate_result) -> None:
        best["J"] = float(intermediate_result.fun)
        if bar is not None:
            bar.update(1)
            bar.set_postfix(J=f"{best['J']:.4g}")

    t_start = time.perf_counter()
    bounds = parameter_bounds(plan0, settings)
    x, evaluations, generations, message = plan0.parameters, 0, 0, "no DE (maxiter 0)"
    if settings.maxiter > 0:
        res = differential_evolution(
            objective, bounds, maxiter=settings.maxiter, popsize=settings.popsize,
            mutation=settings.mutation, recombination=settings.recombination, tol=settings.tol, seed=settings.seed,
            x0=plan0.parameters, init="latinhypercube", polish=False,
            updating="deferred" if workers != 1 else "immediate", workers=workers, callback=callback,
        )
        x, evaluations, generations, message = res.x, int(res.nfev), int(res.nit), str(res.message)
    if bar is not None:
        bar.close()
    polish_record = None
    if settings.polish > 0:
        x, polish_record = _polish(objective, x, bounds, settings.polish, progress)
        evaluations += polish_record["evaluations"]
    plan = plan0.with_parameters(x)
    # the baseline's phase reset needs the phases where this plan really lands (if it
    # diverges there, keep the result and say so)
    warnings_ = []
    try:
        plan = replace(plan, touchdowns=plan_landings(plan, body))
    except FloatingPointError as exc:
        warnings_.append(f"touchdowns kept from the start plan: {exc}")
    j1, terms1 = footstep_cost(plan, body, weights, details=True)
    record = {
        "J_initial": float(j0), "J_optimised": float(j1),
        "terms_initial": _plain(terms0), "terms_optimised": _plain(terms1),
        "settings": _plain(asdict(settings)), "weights": _plain(asdict(weights)),
        "evaluations": evaluations, "generations": generations, "message": message,
        "wall_time_s": time.perf_counter() - t_start, "package_version": __version__,
        "warnings": warnings_, "foot_model": foot_model(body),
    }
    if polish_record is not None:
        record["polish"] = polish_record
    if start is not None:  # J of the plan this round started from (J_initial is the template's)
        record["J_start"] = float(footstep_cost(start, body, weights))
    if previous is not None:
        rounds = list(previous.get("previous_rounds", []))
        rounds.append({k: previous[k] for k in ("J_optimised", "evaluations", "generations", "settings", "weights")
                       if k in previous})
        record["previous_rounds"] = rounds
    return plan, record


def _polish(objective: Callable[[np.ndarray], float], x0: np.ndarray, bounds, max_evaluations: int,
            progress: bool) -> tuple[np.ndarray, dict[str, Any]]:
    """Bounded Powell from x0 for at most ``max_evaluations`` evaluations of ``objective``.

    Returns the best point evaluated (J is not smooth — contacts switch — so the point
    Powell ends on is not taken on trust) and a record: method, evaluations, J before and
    after."""
    best = {"J": float(objective(x0)), "x": np.array(x0, dtype=float), "n": 1}
    j_before = best["J"]
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=max_evaluations, desc="Powell polish", unit="J")

    def f(x: np.ndarray) -> float:
        j = float(objective(x))
        best["n"] += 1
        if j < best["J"]:
            best["J"], best["x"] = j, np.array(x, dtype=float)
        if bar is not None:
            bar.update(1)
            bar.set_postfix(J=f"{best['J']:.4g}")
        return j

    res = minimize(f, x0, method="Powell", bounds=bounds,
                   options={"maxfev": max(1, max_evaluations - 1), "xtol": 1e-4, "ftol": 1e-5})
    if bar is not None:
        bar.close()
    return best["x"], {"method": "Powell (scipy.optimize.minimize, bounded to the DE box)",
                       "evaluations": int(best["n"]), "J_before": j_before, "J_after": best["J"],
                       "message": str(res.message)}


def _plain(d: dict) -> dict:
    return {k: (v.tolist() if isinstance(v, np.ndarray) else (float(v) if isinstance(v, (np.floating, np.bool_)) else v))
            for k, v in d.items()}

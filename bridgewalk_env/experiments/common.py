"""Shared machinery of the paper's experiments: configuration, crossings, deck response, reports.

A **crossing** (:func:`run_crossing`) starts the walker at rest in the plan's initial
state on the rigid approach (``approach`` before the first deck node), walks with the
baseline controller (eq. 13 + balance) and stops when the torso passes the last deck
node plus ``margin``, when the walker falls (``sim.fall_reason``), when the state stops
being finite, or at a time limit. Every control step it records the body, the ground
reaction, the modal state of the bridge and the **deck acceleration** at midspan and
under the walker:

    η̈ = p − 2ζω η̇ − ω² η,    p = Φᵀ Gᵀ F  (F = −grf, the contact forces on the bridge),
    a(x) = G(x) Φ η̈ = deck_surface(x, η̈, 0, …)[0],

with ``p`` from the control step's mean contact forces at the contact points' current
positions (the same map the compiled walk loop uses, ``deck_load_add``), exactly as the
code load model of :mod:`bridgewalk_env.analysis.loads` evaluates its deck. Run with
``ctrl_dt`` = 2 ms (2 physics substeps of 1 ms) so the 10 Hz mode is sampled 50 times a
period.

"Under the walker" is the centre of pressure: the vertical-force-weighted mean x of
the loaded contact points (the torso x in flight).
"""

from __future__ import annotations

import math
import platform
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..config import ConfigError, check_positive, check_range, load_config, to_mapping
from ..sim.man_bridge import COMPLIANCE_RANGE  # one definition of the allowed range

__all__ = [
    "COMPLIANCE_RANGE",
    "GAITS",
    "CrossingSettings",
    "Fig13Settings",
    "ComparisonSettings",
    "ExperimentConfig",
    "load_experiment_config",
    "check_compliance",
    "make_bridge",
    "make_simulator",
    "Crossing",
    "run_crossing",
    "deck_acceleration",
    "modal_acceleration",
    "deck_rows",
    "grf_harmonics",
    "crossing_report",
    "run_metadata",
    "nice_scale",
]

GAITS = ("normal", "legs-together")



# --------------------------------------------------------------------------- config
@dataclass(frozen=True)
class CrossingSettings:
    """How a crossing is run (``crossing:`` in configs/experiments/default.yaml)."""

    dt: float = 1.0e-3
    """Physics substep, s."""
    ctrl_dt: float = 2.0e-3
    """Control / record step, s (2 substeps; 50 samples per period at 10 Hz)."""
    approach: float = 1.1
    """Torso start before the first deck node, m (two footsteps of the rigid approach)."""
    margin: float = 0.55
    """The crossing is complete when the torso passes the last deck node by this, m."""
    time_factor: float = 3.0
    """Time limit = this × the planned time to walk approach + span + margin (-)."""
    settle_time: float = 1.0
    """Start transient left out of the ground-reaction harmonic fit, s."""
    n_harmonics: int = 5
    """Harmonics fitted to the ground reaction (more than the 3 compared, against leakage)."""
    band_limit: float = 15.0
    """Hz; the "walking-band" deck acceleration keeps only the modes at or below this
    (the heel-strike impacts of the walker also ring the local modes at 57–200 Hz,
    which the code load model, smooth at ≤ 3 f_p, cannot excite)."""

    def __post_init__(self) -> None:
        for name in ("dt", "ctrl_dt", "margin", "time_factor"):
            check_positive(name, getattr(self, name))
        check_range("approach", self.approach, 0.0, 10.0)
        check_range("settle_time", self.settle_time, 0.0, 10.0)
        check_positive("band_limit", self.band_limit)
        if self.n_harmonics < 1:
            raise ConfigError(f"n_harmonics must be >= 1, got {self.n_harmonics}")


@dataclass(frozen=True)
class FigureSettings:
    """Figures (``figures:``)."""

    deflection_scale: float | None = None
    """Deck deflection drawn × this; null: chosen so the largest drawn sag is ≈ 10 cm."""
    stick_window: float = 2.0
    """Stick figures: length of the window drawn around midspan, s."""
    n_frames: int = 14
    """Stick figures per window."""
    dpi: int = 110

    def __post_init__(self) -> None:
        if self.deflection_scale is not None:
            check_positive("deflection_scale", self.deflection_scale)
        check_positive("stick_window", self.stick_window)
        if self.n_frames < 2 or self.dpi < 20:
            raise ConfigError("n_frames must be >= 2 and dpi >= 20")


@dataclass(frozen=True)
class Fig12Settings:
    """Rigid ground vs elastic bridge (``fig12:``)."""

    compliances: tuple[float, ...] = (1.0, 16.0)
    """Bridges compared with rigid ground (1 = the nominal 10 Hz bridge)."""


@dataclass(frozen=True)
class Fig13Settings:
    """Critical compliance search (``fig13:``): log grid, then bisection in log c."""

    c_min: float = 1.0
    c_max: float = 1000.0
    n_grid: int = 21
    """Log-spaced grid points in [c_min, c_max] (21 in [1, 1000]: ratio 1.41 between points)."""
    rel_tol: float = 0.02
    """Bisect until c_fail / c_cross − 1 ≤ rel_tol."""
    max_bisections: int = 20

    def __post_init__(self) -> None:
        from ..analysis.stability import check_search_range  # the search's own checks

        check_search_range(self.c_min, self.c_max, self.n_grid, self.rel_tol)
        if self.max_bisections < 0:
            raise ConfigError(f"max_bisections must be >= 0, got {self.max_bisections}")


@dataclass(frozen=True)
class ComparisonSettings:
    """Interacting walker vs the code load model (``comparison:``)."""

    pace_multiples: tuple[float, ...] = (1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0)
    """Interacting crossings on bridges with f1 = k × the walker's pacing frequency."""
    include_nominal: bool = True
    """Also the nominal bridge (f1 ≈ 10 Hz)."""
    code_points: int = 221
    """Code-model crossings on a fine f1 grid (≈ 8 ms each)."""
    f1_min: float = 1.0
    f1_max: float = 12.0

    def __post_init__(self) -> None:
        if not self.pace_multiples or any(not (k > 0 and math.isfinite(k)) for k in self.pace_multiples):
            raise ConfigError("pace_multiples must be a non-empty list of positive numbers")
        if self.code_points < 2:
            raise ConfigError(f"code_points must be >= 2, got {self.code_points}")
        check_positive("f1_min", self.f1_min)
        if not self.f1_max > self.f1_min:
            raise ConfigError(f"f1_max must be > f1_min, got {self.f1_max} <= {self.f1_min}")


@dataclass(frozen=True)
class ExperimentConfig:
    """All experiment settings (``configs/experiments/default.yaml``)."""

    seed: int = 0
    """Seed of the start perturbation (used only with ``perturb``)."""
    perturb: bool = False
    """Perturb the start (joints ±2°, torso velocity ±0.05 m/s); off = nominal start."""
    gaits: tuple[str, ...] = GAITS
    """Gaits of fig12, fig13, fig14 and comparison (fig10 is legs-together, fig11 normal)."""
    crossing: CrossingSettings = field(default_factory=CrossingSettings)
    figures: FigureSettings = field(default_factory=FigureSettings)
    fig12: Fig12Settings = field(default_factory=Fig12Settings)
    fig13: Fig13Settings = field(default_factory=Fig13Settings)
    comparison: ComparisonSettings = field(default_factory=ComparisonSettings)

    def __post_init__(self) -> None:
        for g in self.gaits:
            if g not in GAITS:
                raise ConfigError(f"gaits: unknown gait {g!r}; choose from {', '.join(GAITS)}")
        if not self.gaits:
            raise ConfigError("gaits must not be empty")
        for c in self.fig12.compliances:
            check_compliance(c, "fig12.compliances")

    def to_dict(self) -> dict[str, Any]:
        return to_mapping(self)


def load_experiment_config(source: ExperimentConfig | Mapping[str, Any] | str | Path | None = None) -> ExperimentConfig:
    """The experiment config (default ``configs/experiments/default.yaml``); ValueError on bad keys."""
    return load_config(ExperimentConfig, source, "experiments", "default.yaml", where="experiments")


def check_compliance(c: Any, name: str = "compliance") -> float:
    """``c`` as a float inside :data:`COMPLIANCE_RANGE`, else a ValueError naming ``name``."""
    return check_range(name, c, *COMPLIANCE_RANGE)


def make_bridge(compliance: float = 1.0):
    """The default bridge with compliance ``c`` (checked against :data:`COMPLIANCE_RANGE`)."""
    c = check_compliance(compliance)
    return _default_bridge().with_compliance(c)


_BRIDGE_CACHE: list = []


def _default_bridge():
    from ..bridge import Bridge

    if not _BRIDGE_CACHE:
        _BRIDGE_CACHE.append(Bridge.default())
    return _BRIDGE_CACHE[0]


def make_simulator(gait: str, bridge, settings: CrossingSettings | None = None):
    """A :class:`WalkSimulator` for ``gait`` on ``bridge`` (None: rigid) with ``settings``."""
    from ..sim.simulator import WalkSimulator

    if gait not in GAITS:
        raise ValueError(f"gait must be one of {', '.join(GAITS)}, got {gait!r}")
    s = settings or CrossingSettings()
    return WalkSimulator(gait, bridge=bridge, dt=s.dt, ctrl_dt=s.ctrl_dt, approach=s.approach)


# --------------------------------------------------------------------------- deck
def modal_acceleration(sim, pos: np.ndarray | None = None) -> np.ndarray:
    """η̈ (n_modes,) of the bridge at the end of the last control step.

    ``p`` is the modal force of the contact forces on the bridge (−``sim.grf``, the
    step's mean) at the contact points' current x; ``η̈ = p − 2ζωη̇ − ω²η``.
    ``pos``: the (4, 2) contact point positions if already computed.
    """
    from ..bridge.kernels import deck_load_add

    kd = sim.kdata
    if kd is None:
        return np.zeros(0)
    if pos is None:
        pos, _ = sim.body.contact_point_states(sim.q, sim.qd)
    p = np.zeros(kd.omega.shape[0])
    for c in range(4):
        deck_load_add(float(pos[c, 0]), -float(sim.grf[c, 0]), -float(sim.grf[c, 1]),
                      kd.deck_x0, kd.deck_dx, kd.deck_phi, p)
    return p - 2.0 * kd.zeta * kd.omega * sim.etad - kd.omega**2 * sim.eta


def deck_acceleration(sim, x, max_frequency: float | None = None, acc: np.ndarray | None = None) -> np.ndarray:
    """Vertical deck acceleration (m/s²) at the abscissae ``x`` (m) now; 0 off the deck.

    ``max_frequency`` (Hz): only the modes at or below it (the walking band);
    ``acc``: η̈ if already computed (:func:`modal_acceleration`).
    """
    from ..bridge.kernels import deck_surface

    xs = np.atleast_1d(np.asarray(x, dtype=float))
    kd = sim.kdata
    if kd is None:
        return np.zeros(xs.shape)
    acc = modal_acceleration(sim) if acc is None else acc
    if max_frequency is not None:
        acc = np.where(kd.omega <= 2.0 * np.pi * max_frequency, acc, 0.0)
    zero = np.zeros_like(acc)
    return np.array([deck_surface(float(xi), acc, zero, kd.deck_x0, kd.deck_dx, kd.deck_phi)[0] for xi in xs])


def deck_rows(bridge, x) -> np.ndarray:
    """(len(x), n_modes) vertical deck value of every retained mode at ``x`` (on the deck).

    ``rows @ eta`` is the vertical deck displacement at ``x`` (the same Hermite
    interpolation as the kernels).
    """
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    return np.array([bridge.deck_interpolation(float(xi))[1] @ bridge.mode_shapes for xi in xs])


# --------------------------------------------------------------------------- crossing
@dataclass
class Crossing:
    """Record and outcome of one crossing (arrays one row per control step)."""

    gait: str
    compliance: float | None
    """None on rigid ground."""
    first_frequency: float | None
    summary: dict[str, Any]
    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    q: np.ndarray = field(default_factory=lambda: np.zeros((0, 9)))
    grf: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 2)))
    """(n, 2, 2) surface force on the right / left foot, (Fx, Fy), N."""
    deck_y: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    eta: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    x_cop: np.ndarray = field(default_factory=lambda: np.zeros(0))
    a_mid: np.ndarray = field(default_factory=lambda: np.zeros(0))
    a_under: np.ndarray = field(default_factory=lambda: np.zeros(0))
    a_mid_band: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """Midspan acceleration of the modes ≤ ``band_limit`` only, m/s²."""
    a_under_band: np.ndarray = field(default_factory=lambda: np.zeros(0))
    uy_mid: np.ndarray = field(default_factory=lambda: np.zeros(0))
    dt: float = 0.0
    weight: float = 0.0
    """Body weight, N."""
    x_mid: float | None = None
    deck_x0: float | None = None
    deck_end: float | None = None

    @property
    def crossed(self) -> bool:
        return bool(self.summary["crossed"])


def _check_geometry(sim, x0: float, end_x: float | None) -> float:
    """Validate the start and the goal; return the goal x."""
    if not math.isfinite(x0):
        raise ValueError(f"start x0 must be finite, got {x0}")
    if sim.bridge is None:
        if end_x is None or not math.isfinite(end_x):
            raise ValueError("on rigid ground give end_x, the torso x that ends the walk")
        if end_x <= x0:
            raise ValueError(f"end_x ({end_x} m) must lie ahead of the start ({x0} m)")
        return float(end_x)
    b = sim.bridge
    step = sim.plan.step_length
    if b.span < step:
        raise ValueError(f"the bridge ({b.span:.3g} m) is shorter than one step ({step:.3g} m): nothing to cross")
    if x0 >= sim.deck_end:
        raise ValueError(f"walker placed off the bridge: start x0 = {x0:.3g} m is past the deck end "
                         f"({sim.deck_end:.3g} m); start on the approach, x0 < {b.deck_x0:.3g} m")
    if x0 > b.deck_x0:
        raise ValueError(f"walker placed on the deck at x0 = {x0:.3g} m; a crossing starts on the rigid "
                         f"approach, x0 <= {b.deck_x0:.3g} m")
    if x0 < b.deck_x0 - 10.0:
        raise ValueError(f"walker placed off the bridge: start x0 = {x0:.3g} m is more than 10 m before the "
                         f"deck ({b.deck_x0:.3g} m)")
    goal = sim.deck_end if end_x is None else float(end_x)
    if goal <= x0:
        raise ValueError(f"end_x ({goal} m) must lie ahead of the start ({x0} m)")
    return goal


def run_crossing(sim, settings: CrossingSettings | None = None, *, x0: float | None = None,
                 end_x: float | None = None, seed: int | None = None, perturb: bool = False,
                 record: bool = True) -> Crossing:
    """Walk ``sim`` from the approach over its bridge (or rigid ground up to ``end_x``).

    Parameters
    ----------
    sim : WalkSimulator
        Reset here (``sim.reset(seed, perturb, x0)``).
    settings : CrossingSettings, optional
        ``margin`` past the goal and the time limit.
    x0 : float, optional
        Torso start, m (default ``sim.start_x``: ``approach`` before the deck). Must lie on
        the approach: ``x0 <= deck_x0``.
    end_x : float, optional
        Goal x of the torso before ``margin`` (default: the last deck node); required on
        rigid ground.
    seed, perturb
        Start perturbation (off: the nominal, deterministic start).
    record : bool
        Keep the time histories (else only the summary; faster).

    Returns
    -------
    Crossing
        ``summary``: crossed, fell, fall_reason, stop_reason, steps, time, x_final, …

    Raises
    ------
    ValueError
        Walker placed off the bridge, bridge shorter than one step, no goal on rigid ground.
    """
    s = settings or CrossingSettings()
    x_start = sim.start_x if x0 is None else float(x0)
    goal = _check_geometry(sim, x_start, end_x)
    target = goal + s.margin
    t_limit = s.time_factor * (target - x_start) / sim.speed + 2.0 * sim.plan.step_time
    sim.reset(seed=seed, perturb=perturb, x0=x_start)
    kd = sim.kdata
    bridge = sim.bridge
    x_mid = None if bridge is None else float(bridge.deck_x0 + 0.5 * bridge.span)
    rows_mid = None if bridge is None else deck_rows(bridge, x_mid)[0]
    rec: dict[str, list] = {k: [] for k in ("t", "q", "grf", "deck_y", "eta", "x_cop", "a_mid", "a_under",
                                          "a_mid_band", "a_under_band")}
    reason = None
    while True:
        ok = sim.step()
        if not ok:
            reason = "fell"
        elif kd is not None and not (np.all(np.isfinite(sim.eta)) and np.all(np.isfinite(sim.etad))):
            reason, sim.fall_reason = "fell", "bridge state not finite (numerical divergence)"
        if record and np.all(np.isfinite(sim.q)) and np.all(np.isfinite(sim.qd)):
            fy = sim.grf[:, 1]
            pos, _ = sim.body.contact_point_states(sim.q, sim.qd)
            x_cop = float(fy @ pos[:, 0] / fy.sum()) if fy.sum() > 1.0 else float(sim.q[0])
            rec["t"].append(sim.t)
            rec["q"].append(sim.q.copy())
            rec["grf"].append(sim.grf.reshape(2, 2, 2).sum(axis=1))
            rec["deck_y"].append(sim.deck_y.copy())
            rec["x_cop"].append(x_cop)
            if kd is not None:
                acc = modal_acceleration(sim, pos)
                a = deck_acceleration(sim, (x_mid, x_cop), acc=acc)
                ab = deck_acceleration(sim, (x_mid, x_cop), s.band_limit, acc=acc)
                rec["eta"].append(sim.eta.copy())
                rec["a_mid"].append(a[0])
                rec["a_under"].append(a[1])
                rec["a_mid_band"].append(ab[0])
                rec["a_under_band"].append(ab[1])
        if reason:
            break
        if sim.q[0] >= target:
            reason = "crossed"
            break
        if sim.t >= t_limit:
            reason = "time limit"
            break
    summ = sim.summary()
    summ.update({
        "crossed": reason == "crossed",
        "stop_reason": reason,
        "x_start": x_start,
        "x_goal": goal,
        "x_final": float(sim.q[0]) if np.isfinite(sim.q[0]) else None,
        "time_limit": t_limit,
    })
    if bridge is not None:
        summ["distance_on_deck"] = (float(np.clip(sim.q[0] - bridge.deck_x0, 0.0, bridge.span))
                                    if np.isfinite(sim.q[0]) else None)
    out = Crossing(gait=sim.plan.name, compliance=None if bridge is None else float(bridge.compliance),
                   first_frequency=None if bridge is None else float(bridge.first_frequency), summary=summ,
                   dt=sim.ctrl_dt, weight=float(sim.body.weight), x_mid=x_mid,
                   deck_x0=None if bridge is None else float(bridge.deck_x0),
                   deck_end=None if bridge is None else float(sim.deck_end))
    if record and rec["t"]:
        out.t = np.array(rec["t"])
        out.q = np.array(rec["q"])
        out.grf = np.array(rec["grf"])
        out.deck_y = np.array(rec["deck_y"])
        out.x_cop = np.array(rec["x_cop"])
        if kd is not None:
            out.eta = np.array(rec["eta"])
            out.a_mid = np.array(rec["a_mid"])
            out.a_under = np.array(rec["a_under"])
            out.a_mid_band = np.array(rec["a_mid_band"])
            out.a_under_band = np.array(rec["a_under_band"])
            out.uy_mid = out.eta @ rows_mid
    return out


# --------------------------------------------------------------------------- reports
def grf_harmonics(cr: Crossing, settle_time: float = 1.0, n_harmonics: int = 5) -> dict[str, Any] | None:
    """Dynamic load factors of the total vertical ground reaction after ``settle_time``.

    The pacing frequency is detected from the record (1–3 Hz band); α_i are compared
    with the code's α1 = 0.4, α2 = α3 = 0.1 (configs/loads/setra.yaml). None if the
    record is shorter than two pacing periods.
    """
    from ..analysis.harmonics import detect_pacing_frequency, fit_harmonics
    from ..analysis.loads import load_walker_config

    if cr.t.size == 0:
        return None
    keep = cr.t >= settle_time
    t, fy = cr.t[keep], cr.grf[keep, :, 1].sum(axis=1)
    if t.size < 10 or (t[-1] - t[0]) < 2.0:
        return None
    try:
        f_p = detect_pacing_frequency(t, fy)
        fit = fit_harmonics(t, fy, f_p, n_harmonics)
    except ValueError as exc:
        return {"error": str(exc)}
    code = load_walker_config()
    return {
        "pacing_frequency": fit.pacing_frequency,
        "mean_force": fit.mean,
        "weight_used": fit.weight,
        "alpha": list(fit.alpha),
        "phase": list(fit.phase),
        "residual_rms": fit.residual_rms,
        "n_cycles": fit.n_cycles,
        "window": [float(t[0]), float(t[-1])],
        "code_alpha": list(code.alpha),
        "alpha_over_code": [a / c if c > 0 else None for a, c in zip(fit.alpha, code.alpha)],
    }


def crossing_report(cr: Crossing, settings: CrossingSettings | None = None) -> dict[str, Any]:
    """JSON-ready summary: outcome, deck serviceability (midspan, under walker), GRF DLFs."""
    from ..analysis.serviceability import assess

    s = settings or CrossingSettings()
    out: dict[str, Any] = {"gait": cr.gait, "compliance": cr.compliance, "first_frequency": cr.first_frequency,
                           **cr.summary}
    if cr.a_mid.size:
        window = min(1.0, cr.a_mid.size * cr.dt)
        out["serviceability_midspan"] = assess(cr.a_mid, cr.dt, cr.first_frequency, window).to_dict()
        out["serviceability_under_walker"] = assess(cr.a_under, cr.dt, cr.first_frequency, window).to_dict()
        out["band_limit"] = s.band_limit
        out["serviceability_midspan_band"] = assess(cr.a_mid_band, cr.dt, cr.first_frequency, window).to_dict()
        out["serviceability_under_walker_band"] = assess(cr.a_under_band, cr.dt, cr.first_frequency,
                                                         window).to_dict()
        out["min_midspan_deflection"] = float(cr.uy_mid.min())
        out["min_deck_y_under_feet"] = float(cr.deck_y.min())
    out["grf_harmonics"] = grf_harmonics(cr, s.settle_time, s.n_harmonics)
    return out


def _git_commit() -> str | None:
    try:
        root = Path(__file__).resolve().parents[2]
        r = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        return r.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def run_metadata(experiment: str, config: ExperimentConfig, extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Run metadata written beside every result: config, seed, versions, command, time."""
    import numba

    from .. import __version__

    return {
        "experiment": experiment,
        "package": "bridgewalk",
        "version": __version__,
        "git_commit": _git_commit(),
        "seed": config.seed,
        "perturb": config.perturb,
        "config": config.to_dict(),
        "command": sys.argv,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        **(dict(extra) if extra else {}),
    }


def nice_scale(max_deflection: float, target: float = 0.1) -> float:
    """A round display factor (1, 2, 5 × 10^k) that draws ``max_deflection`` as ≈ ``target`` m."""
    if not max_deflection > 0:
        return 1.0
    raw = target / max_deflection
    k = math.floor(math.log10(raw))
    for m in (5.0, 2.0, 1.0):
        if m * 10**k <= raw:
            return m * 10**k
    return 10**k  # pragma: no cover


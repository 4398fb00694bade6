"""Is the walker's load a person's? Gait timing, per-foot force shape, harmonics of the
total force, torso bob and joint angles of a recorded walk, beside measured people.

The measures a biomechanist reads (``docs/gait.md``, "The walking load"), on a record of
the DESIGN.md trajectory format sampled every control step (10-ms means by default):

- **timing** per stride of each foot (heel strike to its next heel strike, by the one
  heel-strike rule, :mod:`bridgewalk_env.dynamics.events`): the stance fraction (landing
  to the lift-off that starts the swing) and the two double supports (both feet loaded:
  the initial one right after the landing, the terminal one before the lift-off);
- **per-foot vertical force** over % stance (body weights): the largest value in each
  half of the stance (the loading-response and push-off peaks, with their % stance), the
  trough between them, and the count of local maxima with a prominence of at least
  ``PEAK_PROMINENCE`` (a person's M-shape has two; a force that rings has more);
- **total vertical force**: its mean over whole strides and its dynamic load factors at
  the walked pacing frequency (least squares, :func:`bridgewalk_env.gait.harmonics.fit_harmonics`),
  beside Kerr (1998) and Young (2001) (:func:`kerr_dlf1`, :func:`young_dlf`);
- **torso bob**: the range of the torso's height over each footstep and its local maxima
  per footstep (a person's is one smooth rise per footstep, 3–5 cm; Gard, Miff & Kuo 2004);
- **joint angles** over % stride against a normative mean ± k·SD band: the fraction of
  the stride inside it, per joint (:mod:`bridgewalk_env.gait.normative`).

Pure NumPy/SciPy on arrays; the first ``skip_footsteps`` footsteps (the start-up) are left
out of every measure.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from scipy.signal import find_peaks

from ..dynamics.events import MIN_SWING_TIME, detect_heel_strikes, feet_loaded
from .harmonics import fit_harmonics

__all__ = ["PEAK_PROMINENCE", "BOB_PROMINENCE", "Stride", "strides", "stance_profiles", "force_shape",
           "kerr_dlf1", "young_dlf", "band_coverage", "stride_angles", "GaitLoadReport", "gait_load", "DLF_MAX",
           "BOB_RANGE", "plan_load_measures", "cop_backward_travel"]

#: smallest prominence of a local maximum of a foot's vertical force that counts, BW
#: (below it: the 10-ms sampling's wiggle, not a hump)
PEAK_PROMINENCE = 0.02
#: smallest prominence of a local maximum of the torso height that counts, m
BOB_PROMINENCE = 0.002


@dataclass(frozen=True)
class Stride:
    """One stride of one foot: sample indices of its landing, the lift-off that starts its
    swing (first unloaded sample) and its next landing; the two double supports."""

    foot: int
    on: int
    off: int
    next_on: int
    duration: float
    """s."""
    stance_fraction: float
    initial_double_support: float
    """Fraction of the stride, from the landing while the other foot is loaded."""
    terminal_double_support: float
    """Fraction of the stride, from the other foot's loading until the lift-off."""


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of each run of True in a 1-D bool array."""
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def strides(t, grf, weight: float) -> list[Stride]:
    """Every complete stride of either foot in a record, in time order of its landing.

    Parameters
    ----------
    t : (n,) array
        s.
    grf : (n, 2, 2) array
        Surface force on each foot (right, left) × (Fx, Fy), N.
    weight : float
        Body weight, N.
    """
    t, grf = np.asarray(t, dtype=float), np.asarray(grf, dtype=float)
    idx, foot = detect_heel_strikes(t, grf, weight)
    loaded = feet_loaded(grf, weight)
    dt = np.diff(t, append=2.0 * t[-1] - t[-2])  # sample i stands for [t_i, t_i + dt_i)
    out = []
    for f in (0, 1):
        on = idx[foot == f]
        for a, b in zip(on[:-1], on[1:]):
            swings = _runs(~loaded[a:b, f])
            if not swings:
                continue
            off = a + swings[-1][0]  # the swing: the last unloaded run before the next landing
            dur = t[b] - t[a]
            both = _runs(loaded[a:off, 0] & loaded[a:off, 1])
            first = both[0] if both and both[0][0] == 0 else None
            last = both[-1] if both and both[-1][1] == off - a and both[-1] is not first else None
            ini, ter = (0.0 if r is None else float(dt[a + r[0]:a + r[1]].sum()) for r in (first, last))
            out.append(Stride(f, int(a), int(off), int(b), float(dur), float((t[off] - t[a]) / dur),
                              ini / dur, ter / dur))
    return sorted(out, key=lambda s: s.on)


def stance_profiles(t, fy, stances: list[Stride], weight: float, n_points: int = 101) -> np.ndarray:
    """Each stance's vertical force over % stance, (k, n_points), body weights (linear
    interpolation of the samples on [landing, lift-off))."""
    t, fy = np.asarray(t, dtype=float), np.asarray(fy, dtype=float)
    pct = np.linspace(0.0, 100.0, n_points)
    out = np.empty((len(stances), n_points))
    for k, s in enumerate(stances):
        tt = t[s.on:s.off]
        out[k] = np.interp(pct, 100.0 * (tt - tt[0]) / (t[s.off] - tt[0]), fy[s.on:s.off, s.foot] / weight)
    return out


def force_shape(force_bw) -> dict[str, float]:
    """The M-shape measures of one stance's vertical force sampled over the stance, (m,) BW.

    Returns ``peak1``, ``peak1_at`` (the largest value in the first half and its % stance),
    ``peak2``, ``peak2_at`` (second half), ``trough``, ``trough_at`` (the least between the
    two peaks) and ``n_maxima`` (local maxima of prominence >= ``PEAK_PROMINENCE``).
    """
    f = np.asarray(force_bw, dtype=float)
    m = f.shape[0]
    pct = 100.0 * np.arange(m) / max(m - 1, 1)
    half = m // 2
    i1 = int(np.argmax(f[:half + 1]))
    i2 = half + int(np.argmax(f[half:]))
    j = i1 + int(np.argmin(f[i1:i2 + 1]))
    peaks, _ = find_peaks(np.concatenate([[-np.inf], f, [-np.inf]]), prominence=PEAK_PROMINENCE)
    return {"peak1": float(f[i1]), "peak1_at": float(pct[i1]), "peak2": float(f[i2]), "peak2_at": float(pct[i2]),
            "trough": float(f[j]), "trough_at": float(pct[j]), "n_maxima": int(peaks.size)}


def kerr_dlf1(f_p: float) -> float:
    """First dynamic load factor of walking at pacing frequency ``f_p`` (Hz), Kerr (1998)
    (``/work/shared/DATA.md``): −0.2649 f³ + 1.3206 f² − 1.7597 f + 0.7613."""
    return -0.2649 * f_p**3 + 1.3206 * f_p**2 - 1.7597 * f_p + 0.7613


def young_dlf(f_p: float) -> tuple[float, float, float, float]:
    """DLF1–DLF4 at ``f_p`` (Hz), Young (2001): 0.41 (f − 0.95) (at most 0.56),
    0.069 + 0.0056·2f, 0.033 + 0.0064·3f, 0.013 + 0.0065·4f."""
    return (min(0.41 * (f_p - 0.95), 0.56), 0.069 + 0.0056 * 2 * f_p, 0.033 + 0.0064 * 3 * f_p,
            0.013 + 0.0065 * 4 * f_p)


def band_coverage(curve, mean, sd, k: float = 2.0, min_half_width: float = 0.0) -> float:
    """Fraction of the samples of ``curve`` inside mean ± max(k·sd, ``min_half_width``)
    (all (m,), one unit)."""
    c, mu, s = (np.asarray(a, dtype=float) for a in (curve, mean, sd))
    half = np.maximum(k * s, min_half_width)
    return float(np.mean(np.abs(c - mu) <= half))


def stride_angles(t, psi, stride_list: list[Stride], percent) -> np.ndarray:
    """Each stride's joint angles (hip, knee, ankle of the striding foot's leg) over % of the
    stride at ``percent`` (m,): (k, m, 3), in the units of ``psi`` (n, 6)."""
    t, psi = np.asarray(t, dtype=float), np.asarray(psi, dtype=float)
    pc = np.asarray(percent, dtype=float)
    out = np.empty((len(stride_list), pc.shape[0], 3))
    for k, s in enumerate(stride_list):
        tt = t[s.on:s.next_on + 1]
        x = 100.0 * (tt - tt[0]) / (tt[-1] - tt[0])
        for j in range(3):
            out[k, :, j] = np.interp(pc, x, psi[s.on:s.next_on + 1, 3 * s.foot + j])
    return out


@dataclass
class GaitLoadReport:
    """Outcome of :func:`gait_load` (JSON-ready through :meth:`to_dict`)."""

    n_strides: int
    stance_fraction: dict[str, float]
    """mean, min, max over the strides."""
    double_support: dict[str, float]
    """initial / terminal: mean, min, max (fractions of the stride)."""
    force_shape: dict[str, dict[str, float]]
    """Per measure of :func:`force_shape`: mean, min, max over the stances."""
    mean_profile: list[float]
    """Mean vertical force of one foot over % stance (101 points), BW."""
    total_force: dict[str, Any]
    """mean_bw, pacing_frequency (Hz, from the heel strikes), dlf (1..n), kerr_dlf1, young_dlf."""
    torso_bob: dict[str, float]
    """range_mean, range_min, range_max (m) and maxima_per_footstep (mean)."""
    joint_coverage: dict[str, float] = field(default_factory=dict)
    """Per joint: fraction of the mean stride curve inside the normative band."""
    mean_angles: list[list[float]] = field(default_factory=list)
    """Mean hip, knee, ankle over % stride at the normative percentages, degrees."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _stats(values) -> dict[str, float]:
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return {"mean": math.nan, "min": math.nan, "max": math.nan}
    return {"mean": float(v.mean()), "min": float(v.min()), "max": float(v.max())}


def gait_load(t, q, grf, weight: float, skip_footsteps: int = 4, n_harmonics: int = 5, normative=None,
              band_k: float = 2.0, strikes_per_footstep: int = 1) -> GaitLoadReport:
    """The walking-load measures of a recorded walk (module docstring).

    Parameters
    ----------
    t : (n,) array
        s (uniform samples, e.g. ``WalkSimulator.run(record=True)``'s 10-ms means).
    q : (n, 9) array
    grf : (n, 2, 2) array
        Surface force on each foot (right, left) × (Fx, Fy), N.
    weight : float
        Body weight, N.
    skip_footsteps : int
        Heel strikes left out at the start (>= 0).
    n_harmonics : int
        Harmonics fitted to the total vertical force.
    normative : NormativeGait, optional
        Band for the joint angles (``gait.normative.load_normative()``); None: no coverage.
    band_k : float
        Band half-width in SDs.
    strikes_per_footstep : int
        Heel strikes of both feet per footstep: 1 for a normal gait, 2 for legs-together
        (the joining foot's tap is a landing too); the pacing frequency is footsteps per
        second and ``skip_footsteps`` counts footsteps.

    Raises
    ------
    ValueError
        Too few strides after ``skip_footsteps`` (fewer than 2).
    """
    t, q, grf = (np.asarray(a, dtype=float) for a in (t, q, grf))
    if int(skip_footsteps) != skip_footsteps or skip_footsteps < 0:
        raise ValueError(f"skip_footsteps must be an integer >= 0, got {skip_footsteps!r}")
    k = int(strikes_per_footstep)
    if k not in (1, 2):
        raise ValueError(f"strikes_per_footstep must be 1 or 2, got {strikes_per_footstep!r}")
    idx, _ = detect_heel_strikes(t, grf, weight)
    if idx.size <= k * (skip_footsteps + 2):
        raise ValueError(f"the record has {idx.size} heel strikes; need more than "
                         f"{k} x (skip_footsteps + 2) = {k * (skip_footsteps + 2)}")
    start = idx[k * skip_footsteps]
    st = [s for s in strides(t, grf, weight) if s.on >= start]
    if len(st) < 2:
        raise ValueError(f"fewer than 2 complete strides after {skip_footsteps} footsteps")
    fy = grf[:, :, 1]
    prof = stance_profiles(t, fy, st, weight)
    shapes = [force_shape(fy[s.on:s.off, s.foot] / weight) for s in st]
    # total force over whole strides from the first counted landing to the last landing
    end = max(s.next_on for s in st)
    sel = slice(start, end)
    total = fy[sel].sum(axis=1)
    later = idx[idx >= start][::k]  # one landing per footstep
    f_p = (later.size - 1) / (t[later[-1]] - t[later[0]])
    fit = fit_harmonics(t[sel], total, f_p, n_harmonics, weight=weight)
    # torso bob: range per footstep; local maxima over the whole span per footstep
    ranges = [float(np.ptp(q[a:b + 1, 1])) for a, b in zip(later[:-1], later[1:])]
    bumps, _ = find_peaks(q[later[0]:later[-1] + 1, 1], prominence=BOB_PROMINENCE)
    maxima = bumps.size / (later.size - 1)
    report = GaitLoadReport(
        n_strides=len(st),
        stance_fraction=_stats([s.stance_fraction for s in st]),
        double_support={"initial": _stats([s.initial_double_support for s in st]),
                        "terminal": _stats([s.terminal_double_support for s in st])},
        force_shape={k: _stats([s[k] for s in shapes]) for k in shapes[0]},
        mean_profile=[float(v) for v in prof.mean(axis=0)],
        total_force={"mean_bw": float(total.mean() / weight), "pacing_frequency": float(f_p),
                     "dlf": [float(a) for a in fit.alpha], "kerr_dlf1": kerr_dlf1(f_p),
                     "young_dlf": list(young_dlf(f_p))},
        torso_bob={"range_mean": float(np.mean(ranges)), "range_min": float(np.min(ranges)),
                   "range_max": float(np.max(ranges)), "maxima_per_footstep": float(maxima)},
    )
    if normative is not None:
        ang = np.degrees(stride_angles(t, q[:, 3:], st, normative.cycle_percent)).mean(axis=0)
        report.mean_angles = ang.tolist()
        report.joint_coverage = {name: band_coverage(ang[:, j], normative.angle_mean[:, j], normative.angle_sd[:, j],
                                                     band_k) for j, name in enumerate(("hip", "knee", "ankle"))}
    return report


#: bands of a person's load for the gait cost (``CostWeights`` load terms): DLF2–DLF4 of
#: the total vertical force at most this (measured walking ≤ ≈ 0.07; DATA.md, Kerr 1998) ...
DLF_MAX = 0.07
#: ... and the torso's vertical range per footstep, m (COM bob 3–5 cm; Gard, Miff & Kuo 2004)
BOB_RANGE = (0.03, 0.05)


def plan_load_measures(t, q, grf_points, weight: float, step_time: float, footsteps: int,
                       mean_window: float = 0.01, reference=None, reference_ap=None) -> dict[str, float]:
    """The load of a walked plan over its judged footsteps, for the gait cost.

    Over whole footsteps from the start (``footsteps`` × ``step_time``), on ``mean_window``
    means of the force:

    - ``stance_fraction``: the mean over the feet of the fraction of the time loaded (for
      a periodic gait over whole strides, the stance fraction);
    - ``double_support``: the fraction of the time both feet are loaded (both double
      supports of a stride);
    - ``extra_maxima``: local maxima beyond two in each complete stance (a stance that
      begins and ends inside the window), summed;
    - ``dlf_excess``: Σ_{i=2..4} max(0, DLF_i − ``DLF_MAX``) of the total vertical force at
      f_p = 1 / ``step_time``;
    - ``bob_deviation``: the torso's height range over each footstep outside ``BOB_RANGE``
      (m), the mean over the footsteps;
    - ``extra_bumps``: local maxima of the torso height per footstep beyond one;
    - ``force_deviation``: with ``reference``, the RMS over % stance of each complete
      stance's vertical force minus the reference profile (BW), the mean over the complete
      stances (1.0, a whole body weight, when none is complete: the plan never lifts a foot
      and lands it again inside the window); NaN without ``reference``;
    - ``ap_deviation``: the same for the horizontal (fore-aft, + forward) force against
      ``reference_ap`` (NaN without it): a person's brakes ≈ 0.15 BW after heel strike and
      pushes off ≈ 0.2 BW, and two feet pushing against each other in double support (an
      internal force the legs' torques make, invisible in the vertical force) are far from it.

    Parameters
    ----------
    t : (n + 1,) array
        s, uniform.
    q : (n + 1, 9) array
    grf_points : (n, 4, 2) or (n, 2, 2) array
        Force of the surface on each contact point over each step, N; or on each foot (the
        points summed, as a walk's recorded trajectory holds it).
    weight : float
        N.
    step_time, footsteps
        The plan's footstep duration (s) and how many are judged.
    mean_window : float
        s.
    reference : (percent (m,), force (m,)), optional
        A person's vertical force of one foot over % stance, BW (e.g. the Gutenberg mean of
        :func:`bridgewalk_env.gait.normative.load_normative`).
    reference_ap : (percent (k,), force (k,)), optional
        A person's horizontal force of one foot over % stance, BW, + forward (e.g. the
        Fukuchi mean, ``NormativeGait.fx_mean``).
    """
    t, q, g = (np.asarray(a, dtype=float) for a in (t, q, grf_points))
    dt = t[1] - t[0]
    w = max(1, int(round(mean_window / dt)))
    n = min(int(round(footsteps * step_time / dt)), g.shape[0], t.shape[0] - 1) // w * w  # whole windows
    feet = g[:n].reshape(-1, 2, 2, 2).sum(axis=2) if g.shape[1] == 4 else g[:n]  # (n, foot, Fx/Fy)
    feet = feet.reshape(-1, w, 2, 2).mean(axis=1)
    loaded = feet_loaded(feet, weight)
    extra = 0
    references = {1: reference, 0: reference_ap}  # force component: vertical, horizontal
    deviations = {c: [] for c in references}
    for f in (0, 1):
        for a, b in _runs(loaded[:, f]):
            if a > 0 and b < loaded.shape[0]:
                extra += max(0, force_shape(feet[a:b, f, 1] / weight)["n_maxima"] - 2)
                for c, ref in references.items():
                    if ref is not None:
                        deviations[c].append(_profile_rms(feet[a:b, f, c] / weight, *ref))
    tm = t[:n:w]
    fit = fit_harmonics(tm, feet[:, :, 1].sum(axis=1), 1.0 / step_time, 5, weight=weight)
    dlf_excess = float(sum(max(0.0, a - DLF_MAX) for a in fit.alpha[1:4]))
    devs, bumps = [], 0
    judged = max(1, min(footsteps, int((q.shape[0] - 1) * dt / step_time + 1e-9)))  # whole footsteps held
    for k in range(judged):  # footstep k: samples round(k T / dt) to round((k + 1) T / dt)
        y = q[int(round(k * step_time / dt)):int(round((k + 1) * step_time / dt)) + 1, 1]
        r = float(np.ptp(y))
        devs.append(max(0.0, BOB_RANGE[0] - r, r - BOB_RANGE[1]))
        pk, _ = find_peaks(y, prominence=BOB_PROMINENCE)
        bumps += max(0, pk.size - 1)
    return {"stance_fraction": float(loaded.mean()), "double_support": float(np.mean(loaded[:, 0] & loaded[:, 1])),
            "extra_maxima": float(extra), "dlf_excess": dlf_excess, "bob_deviation": float(np.mean(devs)),
            "extra_bumps": float(bumps) / judged,
            "force_deviation": _mean_deviation(deviations[1], reference),
            "ap_deviation": _mean_deviation(deviations[0], reference_ap)}


def _profile_rms(force, percent, ref) -> float:
    """RMS over ``percent`` (m,) of ``force`` (k,) stretched over 0–100 % minus ``ref`` (m,)."""
    walked = np.interp(np.asarray(percent, dtype=float), np.linspace(0.0, 100.0, force.size), force)
    return float(np.sqrt(np.mean((walked - np.asarray(ref, dtype=float)) ** 2)))


def _mean_deviation(deviations: list[float], reference) -> float:
    """The mean of the stances' deviations; 1.0 (a whole body weight) when no stance was
    complete, NaN without a reference."""
    if reference is None:
        return math.nan
    return float(np.mean(deviations)) if deviations else 1.0



def cop_backward_travel(t, pos, grf_points, weight: float, step_time: float, footsteps: int,
                        mean_window: float = 0.01) -> float:
    """How far each loaded foot's centre of pressure moves backwards, m per footstep.

    A person's centre of pressure progresses from the heel to the toe over a stance
    (Perry & Burnfield 2010; the roll-over shape of Hansen, Childress & Knox 2004); a foot
    that rocks heel ↔ toe inside one stance sends it back and forth, and every reversal
    is a hump in that foot's vertical force. Over whole footsteps from the start
    (``footsteps`` × ``step_time``), on ``mean_window`` means, per foot while it is loaded
    (:func:`bridgewalk_env.dynamics.events.feet_loaded`): x_cop = Σ x_c F_y,c / Σ F_y,c over
    its contact points, and the travel is Σ max(0, −Δx_cop) over the consecutive loaded
    means of each stance; the sum over the feet and stances divided by ``footsteps``. A
    stance runs from a landing to the lift-off of a swing: an unloading shorter than
    :data:`~bridgewalk_env.dynamics.events.MIN_SWING_TIME` (a foot that hops off its toe
    and lands back on its heel) stays inside it, so the jump back across it counts.

    Parameters
    ----------
    t : (n + 1,) array
        s, uniform.
    pos : (n + 1, 4, 2) array
        Contact-point positions (heel_r, toe_r, heel_l, toe_l) × (x, y), m.
    grf_points : (n, 4, 2) or (n, 2, 2) array
        Force of the surface on each contact point over each step, N; or on each foot (the
        points summed, as a walk's recorded trajectory holds it).
    weight : float
        N.
    step_time, footsteps
        The plan's footstep duration (s) and how many are judged.
    mean_window : float
        s.
    """
    t, pos, g = (np.asarray(a, dtype=float) for a in (t, pos, grf_points))
    dt = t[1] - t[0]
    w = max(1, int(round(mean_window / dt)))
    n = int(round(footsteps * step_time / dt)) // w * w
    means = g[:n].reshape(-1, w, 4, 2).mean(axis=1)  # (m, point, Fx/Fy)
    loaded = feet_loaded(means, weight)
    load = means[:, :, 1].reshape(-1, 2, 2).sum(axis=2)  # (m, foot)
    moment = (pos[:n, :, 0] * g[:n, :, 1]).reshape(-1, w, 2, 2).mean(axis=1)  # (m, foot, point)
    gap = MIN_SWING_TIME / (w * dt)  # means: an unloading shorter than a swing is inside the stance
    travel = 0.0
    for f in (0, 1):
        idx = np.flatnonzero(loaded[:, f])
        if idx.size < 2:
            continue
        x = moment[idx, f].sum(axis=1) / load[idx, f]
        same_stance = np.diff(idx) < gap
        travel += float((np.maximum(0.0, -np.diff(x)) * same_stance).sum())
    return travel / footsteps

#: the load of a person, as issue 15's acceptance states it (normal walking, closed loop,
#: after the start-up; sources in ``docs/gait.md``): (low, high) per measure of
#: :class:`GaitLoadReport`. Stance and each double support as fractions of the stride
#: (Perry & Burnfield 2010, Winter 2009; Fukuchi 2018 0.603 / 0.204); the per-foot M-shape
#: in BW and % stance (Gutenberg 2021 band); DLF2–4 of the total force; torso bob in m
#: (Gard, Miff & Kuo 2004); joint-angle coverage of the normative ± 2 SD band.
PERSON_BANDS: dict[str, tuple[float, float]] = {
    "stance_fraction": (0.58, 0.64),
    "double_support": (0.08, 0.14),
    "peak1": (1.05, 1.30), "peak1_at": (15.0, 35.0),
    "peak2": (1.05, 1.30), "peak2_at": (65.0, 85.0),
    "trough": (0.60, 0.85),
    "n_maxima": (1.0, 2.0),
    "mean_bw": (0.99, 1.01),
    "dlf1_vs_kerr": (0.65, 1.35),
    "dlf2": (0.0, 0.10), "dlf3": (0.0, 0.10), "dlf4": (0.0, 0.10),
    "bob": (0.03, 0.05),
    "bob_maxima": (1.0, 1.0),
    "coverage": (0.90, 1.0),
}


def person_measures(report: GaitLoadReport) -> dict[str, float]:
    """The measures :data:`PERSON_BANDS` bounds, from a :func:`gait_load` report: means over
    the strides (the local maxima: the most of any stance); each double support (initial and terminal) and each joint's coverage
    enter separately, as ``double_support_initial`` / ``_terminal`` and ``coverage_<joint>``."""
    fs, tf = report.force_shape, report.total_force
    out = {"stance_fraction": report.stance_fraction["mean"],
           "double_support_initial": report.double_support["initial"]["mean"],
           "double_support_terminal": report.double_support["terminal"]["mean"]}
    out.update({k: fs[k]["mean"] for k in ("peak1", "peak1_at", "peak2", "peak2_at", "trough")})
    out["n_maxima"] = fs["n_maxima"]["max"]
    out["mean_bw"] = tf["mean_bw"]
    out["dlf1_vs_kerr"] = tf["dlf"][0] / tf["kerr_dlf1"]
    out.update({f"dlf{i}": tf["dlf"][i - 1] for i in (2, 3, 4)})
    out["bob"] = report.torso_bob["range_mean"]
    out["bob_maxima"] = report.torso_bob["maxima_per_footstep"]
    out.update({f"coverage_{j}": v for j, v in report.joint_coverage.items()})
    return out


def person_deficits(report: GaitLoadReport) -> dict[str, float]:
    """How far each measure of :func:`person_measures` lies outside its band of
    :data:`PERSON_BANDS`, in band widths (0 inside; a band of zero width counts in the
    measure's own units). All zero: the walk loads the ground like a person."""
    out = {}
    for name, value in person_measures(report).items():
        key = "double_support" if name.startswith("double_support") else (
            "coverage" if name.startswith("coverage") else name)
        lo, hi = PERSON_BANDS[key]
        width = (hi - lo) or 1.0
        out[name] = float(max(0.0, lo - value, value - hi) / width) if math.isfinite(value) else math.inf
    return out

"""The figure a biomechanist reads first: the walker's per-foot ground reaction over %
stance and its joint angles over % stride, beside measured people
(:mod:`bridgewalk_env.gait.normative`; matplotlib, Agg, atomic write)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..io import save_figure
from ..gait.load import stance_profiles, stride_angles, strides

__all__ = ["plot_gait_against_normative"]


def plot_gait_against_normative(t, q, grf, weight: float, normative, path: str | Path, skip_footsteps: int = 4,
                                title: str = "", band_k: float = 2.0) -> Path:
    """Per-foot vertical and horizontal GRF over % stance (every stance thin, their mean
    thick; the normative vertical and fore-aft mean ± SD bands) and hip, knee, ankle over % stride
    (mean ± ``band_k`` SD band), after ``skip_footsteps`` heel strikes.

    Parameters
    ----------
    t : (n,) array
    q : (n, 9) array
    grf : (n, 2, 2) array
        Surface force on each foot (right, left) × (Fx, Fy), N.
    weight : float
        N.
    normative : NormativeGait
    path : str or Path
        PNG.
    """
    from matplotlib.figure import Figure

    t, q, grf = (np.asarray(a, dtype=float) for a in (t, q, grf))
    st = strides(t, grf, weight)
    if len(st) > skip_footsteps:
        st = st[skip_footsteps:]
    fig = Figure(figsize=(11.0, 7.5))
    axes = fig.subplots(2, 3)
    pct = np.linspace(0.0, 100.0, 101)
    n = normative
    for row, (comp, label) in enumerate(((1, "vertical"), (0, "horizontal (+ forward)"))):
        ax = axes[row, 0] if row == 0 else axes[1, 0]
        prof = stance_profiles(t, grf[:, :, comp], st, weight) if st else np.zeros((0, 101))
        for p in prof:
            ax.plot(pct, p, color="C0", lw=0.4, alpha=0.35)
        if prof.size:
            ax.plot(pct, prof.mean(axis=0), color="C0", lw=2.0, label=f"walker, mean of {len(prof)} stances")
        if comp == 1:
            ax.fill_between(n.stance_percent, n.force_mean - n.force_sd, n.force_mean + n.force_sd, color="0.6",
                            alpha=0.35, label="people: mean ± SD (Gutenberg 2021)")
            ax.plot(n.stance_percent, n.force_mean, color="0.3", lw=1.2)
        elif getattr(n, "fx_mean", None) is not None:
            ax.fill_between(n.fx_stance_percent, n.fx_mean - n.fx_sd, n.fx_mean + n.fx_sd, color="0.6",
                            alpha=0.35, label="people: mean ± SD (Fukuchi 2018, treadmill)")
            ax.plot(n.fx_stance_percent, n.fx_mean, color="0.3", lw=1.2)
        ax.set_xlabel("% stance")
        ax.set_ylabel(f"{label} GRF of one foot (BW)")
        ax.axhline(0.0, color="0.8", lw=0.6)
        ax.legend(fontsize=7, loc="lower center")
    names = ("hip (+ flexion)", "knee (+ extension)", "ankle (+ dorsiflexion)")
    cells = ((0, 1), (0, 2), (1, 1))
    ang = np.degrees(stride_angles(t, q[:, 3:], st, n.cycle_percent)) if st else np.zeros((0, 51, 3))
    for j, (r, c) in enumerate(cells):
        ax = axes[r, c]
        mu, sd = n.angle_mean[:, j], n.angle_sd[:, j]
        ax.fill_between(n.cycle_percent, mu - band_k * sd, mu + band_k * sd, color="0.6", alpha=0.35,
                        label=f"people: mean ± {band_k:g} SD (Fukuchi 2018)")
        ax.plot(n.cycle_percent, mu, color="0.3", lw=1.2)
        for a in ang:
            ax.plot(n.cycle_percent, a[:, j], color="C3", lw=0.4, alpha=0.35)
        if ang.size:
            ax.plot(n.cycle_percent, ang[:, :, j].mean(axis=0), color="C3", lw=2.0, label="walker, mean")
        ax.set_xlabel("% stride (0 = heel strike)")
        ax.set_ylabel(f"{names[j]} (deg)")
        ax.legend(fontsize=7, loc="best")
    ax = axes[1, 2]
    tt = t - t[0]
    ax.plot(tt, grf[:, :, 1].sum(axis=1) / weight, color="k", lw=0.8, label="total vertical GRF")
    ax.plot(tt, grf[:, 0, 1] / weight, color="C0", lw=0.6, label="right")
    ax.plot(tt, grf[:, 1, 1] / weight, color="C1", lw=0.6, label="left")
    if st:
        ax.set_xlim(tt[st[0].on], min(tt[-1], tt[st[0].on] + 3.0))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("vertical GRF (BW)")
    ax.legend(fontsize=7, loc="upper right")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    save_figure(fig, path, dpi=100)
    return path

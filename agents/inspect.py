"""What a residual policy does: one recorded episode per controller, and a figure of it.

:func:`record_episode` runs one seeded episode (exactly ``env.reset(seed=s,
options={"compliance": c})``) with a controller and keeps, per control step, the state,
the normalised action, the residual torque, the total joint torque and the deck under
the feet. :func:`plot_residuals` draws the residual torques against time and averaged
over the stride phase, beside the torso motion and the deck, for several controllers.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np
from gymnasium.utils import seeding

from bridgewalk_env.envs import vector_kernel as VK
from bridgewalk_env.envs.batch import JOINT_NAMES, WalkerBatch, draw_episode
from bridgewalk_env.envs.config import load_env_config
from bridgewalk_env.envs.registration import MAX_EPISODE_STEPS
from bridgewalk_env.io import save_figure

from .evaluation import act

__all__ = ["record_episode", "plot_residuals"]


def record_episode(controller, compliance: float, seed: int = 10_000, env_kwargs: dict | None = None,
                   max_steps: int = MAX_EPISODE_STEPS) -> dict[str, Any]:
    """One episode of ``controller`` at ``compliance``; arrays per control step.

    Returns
    -------
    dict
        ``t (n,)``, ``q (n, 9)``, ``action (n, 6)`` (normalised, clipped), ``residual (n, 6)``
        N·m, ``u (n, 6)`` total joint torque N·m, ``phase (n,)`` stride phase in [0, 1),
        ``deck_y (n, 2)`` deck under the right/left foot m, ``status`` (running / fell /
        non_finite / success), ``compliance``, ``first_frequency``.
    """
    config = load_env_config(None, **(env_kwargs or {}))
    batch = WalkerBatch(1, config)
    rng, _ = seeding.np_random(int(seed))
    c, sim_seed = draw_episode(rng, config, {"compliance": compliance})
    batch.start(0, c, sim_seed)
    one = np.ones(1, dtype=bool)
    batch.observe(one)
    rows: dict[str, list] = {k: [] for k in ("t", "q", "action", "residual", "u", "phase", "deck_y")}
    for _ in range(int(max_steps)):
        a = act(controller, batch.obs)
        batch.step(one, a)
        rows["t"].append(batch.t[0])
        rows["q"].append(batch.q[0].copy())
        rows["action"].append(a[0])
        rows["residual"].append(a[0] * batch.res_limits[0])
        rows["u"].append(batch.u[0].copy())
        rows["phase"].append(np.arctan2(batch.obs[0, 17], batch.obs[0, 18]) / (2 * np.pi) % 1.0)
        rows["deck_y"].append(batch.deck_y[0].copy())
        if batch.status[0] != VK.RUNNING:
            break
    out = {k: np.array(v) for k, v in rows.items()}
    names = {VK.RUNNING: "running", VK.FELL: "fell", VK.NON_FINITE: "non_finite", VK.SUCCESS: "success"}
    out.update(status=names[int(batch.status[0])], compliance=float(c),
               first_frequency=float(batch.first_frequency[0]))
    return out


def plot_residuals(path: str | Path, episodes: Mapping[str, dict[str, Any]]) -> None:
    """Figure of recorded episodes (``{name: record_episode(...)}``): torques, torso, deck."""
    from bridgewalk_env.experiments.figures import close, figure

    fig, ax = figure(4, 2, figsize=(12.0, 10.0))
    bins = np.linspace(0.0, 1.0, 41)
    centre = 0.5 * (bins[1:] + bins[:-1])
    for k, (name, ep) in enumerate(episodes.items()):
        t = ep["t"]
        tag = f"{name} ({ep['status']}, c = {ep['compliance']:.3g}, f1 = {ep['first_frequency']:.2f} Hz)"
        ax[0, 0].plot(t, ep["q"][:, 1], color=f"C{k}", lw=0.9, label=tag)
        ax[1, 0].plot(t, np.degrees(ep["q"][:, 2]), color=f"C{k}", lw=0.9, label=name)
        ax[2, 0].plot(t, 1e3 * ep["deck_y"].min(axis=1), color=f"C{k}", lw=0.9, label=name)
        ax[3, 0].plot(t, np.abs(ep["residual"]).mean(axis=1), color=f"C{k}", lw=0.7, label=name)
        # stride-phase averages of the residual torque per joint (right leg; the left is mirrored)
        for j, (row, col) in enumerate(((0, 1), (1, 1), (2, 1))):
            for side, ls in ((0, "-"), (3, "--")):
                idx = np.digitize(ep["phase"] if side == 0 else (ep["phase"] + 0.5) % 1.0, bins) - 1
                r = ep["residual"][:, j + side]
                mean = np.array([r[idx == b].mean() if np.any(idx == b) else np.nan for b in range(len(centre))])
                ax[row, col].plot(centre, mean, color=f"C{k}", ls=ls, lw=1.0,
                                  label=f"{name}, {JOINT_NAMES[j + side]}")
    ax[0, 0].set_ylabel("torso height y2 (m)")
    ax[0, 0].legend(fontsize=7)
    ax[1, 0].set_ylabel("torso pitch (deg)")
    ax[2, 0].set_ylabel("deck under the feet,\nlower of the two (mm)")
    ax[3, 0].set_ylabel("mean |residual| (N·m)")
    ax[3, 0].set_xlabel("t (s)")
    for j, row in enumerate((0, 1, 2)):
        joint = JOINT_NAMES[j].split("_")[0]
        ax[row, 1].set_ylabel(f"{joint} residual (N·m)")
        ax[row, 1].axhline(0.0, color="0.6", lw=0.6)
        ax[row, 1].legend(fontsize=6, ncol=2)
    ax[0, 1].set_title("residual torque averaged over the stride phase\n"
                       "(0 = right-foot plan start; left leg shifted by half a stride, dashed)", fontsize=9)
    ax[2, 1].set_xlabel("stride phase of the leg")
    ax[3, 1].axis("off")
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    close(fig)

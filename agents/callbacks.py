"""Training callbacks: periodic evaluation at fixed bridge compliances, best-model keeping.

Checkpoints use SB3's own ``CheckpointCallback`` (with the ``VecNormalize`` statistics
and, for off-policy algorithms, the replay buffer); see :mod:`agents.training`.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any, Sequence

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from bridgewalk_env.io import atomic_path

from .evaluation import LearnedController, run_episodes, success_rate

__all__ = ["ComplianceEvalCallback"]


class ComplianceEvalCallback(BaseCallback):
    """Evaluate the current policy at fixed compliances every ``eval_freq`` env steps.

    Logs ``eval/success_c<c>`` per compliance and ``eval/success_rate`` (their mean) to
    the SB3 logger, appends every evaluation to ``<run>/evaluations.json``, and keeps the
    best policy so far (highest mean success rate, ties broken by mean distance walked)
    as ``best_model.zip`` + ``best_vecnormalize.pkl``.

    Parameters
    ----------
    run_dir : Path
    compliances : sequence of float
    n_episodes : int
        Episodes per compliance (seeds ``seed``, ``seed + 1``, …). The default 5 000 is a
        validation set: apart from the training seeds (0 …) and from ``evaluate.py``'s
        test seeds (10 000 …), so picking the best model does not see the test episodes.
    eval_freq : int
        Environment steps (all envs together) between evaluations.
    env_kwargs : dict
    seed : int
    """

    def __init__(self, run_dir: Path, compliances: Sequence[float], n_episodes: int, eval_freq: int,
                 env_kwargs: dict | None = None, seed: int = 5_000, verbose: int = 0):
        super().__init__(verbose)
        self.run_dir = Path(run_dir)
        self.compliances = [float(c) for c in compliances]
        self.n_episodes = int(n_episodes)
        self.eval_freq = int(eval_freq)
        self.env_kwargs = dict(env_kwargs or {})
        self.seed = int(seed)
        self.history: list[dict] = []
        self.best_score: tuple[float, float] | None = None
        self._next = 0
        path = self.run_dir / "evaluations.json"
        if path.exists():  # a resumed run continues its record
            self.history = json.loads(path.read_text())
            if self.history:
                self.best_score = max((h["success_rate"], h["distance_mean"]) for h in self.history)

    def _init_callback(self) -> None:
        # the model's count: the callback's own num_timesteps is still 0 here (SB3 sets it in
        # on_training_start), so a resumed run would evaluate at every step until it caught up
        self._next = (self.model.num_timesteps // self.eval_freq + 1) * self.eval_freq

    def _controller(self) -> LearnedController:
        vn = self.model.get_vec_normalize_env()
        if vn is None or not vn.norm_obs:
            return LearnedController(self.model)
        return LearnedController(self.model, copy.deepcopy(vn.obs_rms), vn.clip_obs, vn.epsilon)

    def evaluate(self) -> dict:
        res = run_episodes(self._controller(), self.compliances, self.n_episodes, seed=self.seed,
                           env_kwargs=self.env_kwargs, with_mos=False)
        per_c = {c: success_rate(r for r in res if r.compliance == c) for c in self.compliances}
        return {"timesteps": int(self.num_timesteps), "success": {str(c): v for c, v in per_c.items()},
                "success_rate": float(np.mean(list(per_c.values()))),
                "distance_mean": float(np.mean([r.distance for r in res]))}

    def _on_step(self) -> bool:
        if self.num_timesteps < self._next:
            return True
        self._next += self.eval_freq
        entry = self.evaluate()
        self.history.append(entry)
        for c, v in entry["success"].items():
            self.logger.record(f"eval/success_c{float(c):g}", v)
        self.logger.record("eval/success_rate", entry["success_rate"])
        self.logger.record("eval/distance_mean", entry["distance_mean"])
        score = (entry["success_rate"], entry["distance_mean"])
        if self.best_score is None or score > self.best_score:
            self.best_score = score
            save_model(self.model, self.run_dir / "best_model.zip", self.run_dir / "best_vecnormalize.pkl")
        with atomic_path(self.run_dir / "evaluations.json") as tmp:
            tmp.write_text(json.dumps(self.history, indent=1))
        if self.verbose:
            print(f"eval at {entry['timesteps']} steps: success {entry['success']}")
        return True


def save_model(model: Any, path: Path, vecnormalize_path: Path | None = None) -> None:
    """Save ``model`` (and its VecNormalize statistics) atomically: a crash leaves the old files."""
    with atomic_path(path) as tmp:
        model.save(tmp)  # the temporary name ends in .zip, so SB3 writes exactly there
    vn = model.get_vec_normalize_env()
    if vecnormalize_path is not None and vn is not None:
        with atomic_path(vecnormalize_path) as tmp:
            vn.save(tmp)

"""BridgeWalk-v0's native vector env as a stable-baselines3 ``VecEnv``.

SB3 expects *same-step* autoreset (an episode that ends is reset inside the ``step``
that ended it; the last observation goes to ``info["terminal_observation"]`` and a time
limit is flagged by ``info["TimeLimit.truncated"]``), while Gymnasium's vector envs reset
on the *next* step. :class:`BridgeWalkVecEnv` adapts
:class:`bridgewalk_env.envs.vector.BridgeWalkVectorEnv` — all walkers in one compiled
call — to SB3's convention (a Dict observation, ``observation="dict"``, as SB3's dict of
arrays). Per-env reset options (``set_options``) are honoured, so an
evaluation can put every env on its own bridge compliance in one batch.
"""

from __future__ import annotations

from typing import Any, Sequence

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

from bridgewalk_env.envs.registration import MAX_EPISODE_STEPS
from bridgewalk_env.envs.vector import BridgeWalkVectorEnv

__all__ = ["BridgeWalkVecEnv"]


def _env_info(infos: dict[str, Any], i: int) -> dict[str, Any]:
    """Env i's info dict from Gymnasium's batched info (values + ``_key`` masks), as Python scalars."""
    return {k: v[i].item() for k, v in infos.items() if not k.startswith("_") and infos[f"_{k}"][i]}


class BridgeWalkVecEnv(VecEnv):
    """``num_envs`` BridgeWalk-v0 walkers stepped in one compiled call, for SB3.

    Parameters
    ----------
    num_envs : int
    max_episode_steps : int or None
        Time limit (the registration's, 3000 control steps, by default).
    **env_kwargs
        Passed to :class:`~bridgewalk_env.envs.vector.BridgeWalkVectorEnv` (``config``
        or config overrides such as ``privileged=True``).
    """

    def __init__(self, num_envs: int, max_episode_steps: int | None = MAX_EPISODE_STEPS, **env_kwargs: Any):
        self.venv = BridgeWalkVectorEnv(num_envs, max_episode_steps=max_episode_steps, **env_kwargs)
        self.render_mode = None
        super().__init__(self.venv.num_envs, self.venv.single_observation_space, self.venv.single_action_space)
        self._actions: np.ndarray | None = None

    # ------------------------------------------------------------------ reset
    def _reset_envs(self, mask: np.ndarray) -> np.ndarray:
        """Reset the masked envs with their pending seeds and options; returns all observations."""
        obs = None
        # the vector env takes one options dict per call: group the envs by their options
        groups: dict[tuple, list[int]] = {}
        for i in np.flatnonzero(mask):
            groups.setdefault(tuple(sorted((self._options[i] or {}).items())), []).append(int(i))
        for key, idx in groups.items():
            sub = np.zeros(self.num_envs, dtype=bool)
            sub[idx] = True
            seeds = [self._seeds[i] if sub[i] else None for i in range(self.num_envs)]
            obs, infos = self.venv.reset(seed=seeds, options={**dict(key), "reset_mask": sub})
            for i in idx:
                self.reset_infos[i] = _env_info(infos, i)
                self._seeds[i] = None
        return obs

    def reset(self) -> np.ndarray:
        obs = self._reset_envs(np.ones(self.num_envs, dtype=bool))
        self._reset_seeds()
        # options stay: SB3 resets them after reset(), but evaluation wants them on every
        # autoreset too; callers clear them with set_options(None)
        return obs

    def set_options(self, options: list[dict] | dict | None = None) -> None:
        """Reset options for every later reset (also autoresets), e.g. ``{"compliance": 50.0}``."""
        if options is None:
            options = {}
        if isinstance(options, dict):
            self._options = [dict(options) for _ in range(self.num_envs)]
        else:
            if len(options) != self.num_envs:
                raise ValueError(f"options must have num_envs = {self.num_envs} entries, got {len(options)}")
            self._options = [dict(o or {}) for o in options]

    def _reset_options(self) -> None:  # keep the options across resets (see set_options)
        pass

    # ------------------------------------------------------------------ step
    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self):
        obs, rewards, terminated, truncated, infos = self.venv.step(self._actions)
        dones = terminated | truncated
        n = self.num_envs
        out: list[dict[str, Any]] = []
        for i in range(n):
            info = _env_info(infos, i)
            if dones[i]:
                info["terminal_observation"] = self.venv.observation_format.row(obs, i)
                info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            out.append(info)
        if dones.any():
            obs = self._reset_envs(dones)
        return obs, rewards.astype(np.float32), dones, out  # obs: new arrays from the vector env

    # ------------------------------------------------------------------ the rest of VecEnv
    def close(self) -> None:
        self.venv.close()

    def _indices(self, indices: VecEnvIndices) -> Sequence[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name == "render_mode":
            return [None for _ in self._indices(indices)]
        value = getattr(self.venv, attr_name)
        return [value for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        raise AttributeError(f"BridgeWalkVecEnv does not set attribute {attr_name!r} on its envs")

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list[Any]:
        raise AttributeError(f"BridgeWalkVecEnv has no per-env method {method_name!r}")

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        return [False for _ in self._indices(indices)]

    @property
    def batch(self):
        """The underlying :class:`~bridgewalk_env.envs.batch.WalkerBatch` (state arrays)."""
        return self.venv.batch

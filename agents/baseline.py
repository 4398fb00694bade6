"""The spline+PD baseline as a policy: zero residual torque.

BridgeWalk-v0's action is a residual on top of the baseline controller (paper eq. 13 +
balance terms, ``bridgewalk_env/control/baseline.py``), so the baseline *is* the policy
that always answers 0. :class:`BaselinePolicy` has the ``predict`` interface of an SB3
model, so evaluation code treats both the same way.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["BaselinePolicy"]


class BaselinePolicy:
    """Zero residual for every observation (the unchanged baseline controller)."""

    name = "baseline"
    action_dim = 6

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: np.ndarray | None = None,
                deterministic: bool = True) -> tuple[np.ndarray, None]:
        """Actions for a batch ``(n, obs_dim)`` (or one ``(obs_dim,)``) observation: zeros ``(n, 6)``."""
        obs = np.asarray(observation)
        shape = (obs.shape[0], self.action_dim) if obs.ndim == 2 else (self.action_dim,)
        return np.zeros(shape, dtype=np.float32), None

    def __repr__(self) -> str:
        return "BaselinePolicy()"

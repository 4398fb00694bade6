"""Top layer: stable-baselines3 agents on BridgeWalk-v0 — training, loading, evaluation of
the stability margin, reports (imports bridgewalk_env; the physics never imports this).

The residual-friendly start for plain SB3 code: ``from agents import residual_start``
(``model = residual_start(PPO("MlpPolicy", env))``; :mod:`agents.residual`).
"""

from .residual import residual_start  # light: torch and SB3 load on first call

__all__ = ["residual_start"]

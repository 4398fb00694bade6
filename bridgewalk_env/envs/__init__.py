"""Gymnasium environments: BridgeWalk-v0 (:mod:`.bridgewalk`), its vector form (:mod:`.vector`)
and the task suite registered with it (:mod:`.registration`, ``task_ids()``).

Importing this package is light; the env modules (numba kernels) load on first use.
"""

from .registration import ENV_ID, MAX_EPISODE_STEPS, TASKS, register_envs, task_ids

__all__ = ["ENV_ID", "MAX_EPISODE_STEPS", "TASKS", "register_envs", "task_ids", "BridgeWalkEnv",
           "BridgeWalkVectorEnv"]


def __getattr__(name: str):
    if name == "BridgeWalkEnv":
        from .bridgewalk import BridgeWalkEnv

        return BridgeWalkEnv
    if name == "BridgeWalkVectorEnv":
        from .vector import BridgeWalkVectorEnv

        return BridgeWalkVectorEnv
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

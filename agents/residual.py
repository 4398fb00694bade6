"""The residual-friendly start of a policy, for plain stable-baselines3 code.

Plain ``PPO("MlpPolicy", env)`` on BridgeWalk starts with a random mean action and
σ = 1 noise on the normalised residual: a full-size random torque on top of a baseline
that already walks, so the first episodes all fall. :func:`residual_start` makes a new
model start *as* the baseline instead: the layer that outputs the mean action is zeroed
(the deterministic action is exactly 0 for any observation) and the exploration spread is
small. ``agents.factory.make_model`` (``train.py``) calls it; so can anyone::

    import gymnasium as gym
    from stable_baselines3 import PPO
    import bridgewalk_env
    from agents import residual_start

    model = residual_start(PPO("MlpPolicy", gym.make("BridgeWalk-v0")))
"""

from __future__ import annotations

from typing import Any, Literal

__all__ = ["residual_start", "RESIDUAL_ALGOS", "shipped_log_std_init"]

#: the algorithms whose policy layout :func:`residual_start` knows
RESIDUAL_ALGOS = ("ppo", "sac", "td3")


def shipped_log_std_init(algo: str) -> float | None:
    """The starting log σ of ``algo`` in its shipped hyperparameters (``configs/agents/<algo>.yaml``,
    BridgeWalk-v0 section; PPO −1.6: σ = 0.2 of the residual limit), None if it has none (TD3)."""
    from bridgewalk_env.config import default_config_path, load_yaml
    from bridgewalk_env.envs.registration import ENV_ID

    if algo not in RESIDUAL_ALGOS:
        raise ValueError(f"algo must be one of {', '.join(RESIDUAL_ALGOS)}, got {algo!r}")
    hp = load_yaml(default_config_path("agents", f"{algo}.yaml"))[ENV_ID]
    value = (hp.get("policy_kwargs") or {}).get("log_std_init")
    return None if value is None else float(value)


def _algo_of(model: Any) -> str:
    from stable_baselines3 import PPO, SAC, TD3

    for name, cls in (("ppo", PPO), ("sac", SAC), ("td3", TD3)):
        if isinstance(model, cls):
            return name
    raise ValueError(f"residual_start knows PPO, SAC and TD3 models, got a {type(model).__name__}")


def residual_start(model: Any, log_std_init: float | None | Literal["shipped"] = "shipped") -> Any:
    """Make a new SB3 model start as the baseline: zero mean action, small exploration.

    - PPO: ``policy.action_net`` (the Gaussian's mean) zeroed; ``policy.log_std`` set.
    - SAC: the actor's ``mu`` layer zeroed (tanh(0) = 0); its ``log_std`` layer made the
      constant ``log_std_init`` (zero weights).
    - TD3: the actor's last linear layer zeroed, and the target actor copied from it
      (exploration is the algorithm's ``action_noise``).

    Works for any policy class with that layout (``MlpPolicy``, ``MultiInputPolicy`` for
    ``observation="dict"``). Consumes no random numbers: a seeded model stays reproducible.

    Parameters
    ----------
    model : PPO, SAC or TD3
        A model just built (before ``learn``).
    log_std_init : float, None or "shipped"
        Starting log σ of the exploration spread on the normalised action. ``"shipped"``
        (default): the value in ``configs/agents/<algo>.yaml`` (PPO −1.6, SAC −2.0; TD3
        none); None: leave the spread as SB3 built it. A number for TD3 is refused.

    Returns
    -------
    model
        The same model, changed in place (so ``model = residual_start(PPO(...))`` reads).

    Raises
    ------
    ValueError
        Another algorithm, a non-finite ``log_std_init``, or a number for TD3.
    """
    import math

    import torch

    algo = _algo_of(model)
    if isinstance(log_std_init, str):
        if log_std_init != "shipped":
            raise ValueError(f"log_std_init must be a number, None or 'shipped', got {log_std_init!r}")
        log_std_init = shipped_log_std_init(algo)
    elif log_std_init is not None:
        if isinstance(log_std_init, bool) or not math.isfinite(float(log_std_init)):
            raise ValueError(f"log_std_init must be a finite number, None or 'shipped', got {log_std_init!r}")
        if algo == "td3":
            raise ValueError("log_std_init: TD3's policy has no spread (its exploration is action_noise); give None")
    with torch.no_grad():
        if algo == "ppo":
            model.policy.action_net.weight.zero_()
            model.policy.action_net.bias.zero_()
            if log_std_init is not None:
                model.policy.log_std.fill_(float(log_std_init))
        elif algo == "sac":
            model.actor.mu.weight.zero_()
            model.actor.mu.bias.zero_()
            if log_std_init is not None:
                model.actor.log_std.weight.zero_()
                model.actor.log_std.bias.fill_(float(log_std_init))
        else:
            last = [m for m in model.actor.mu if isinstance(m, torch.nn.Linear)][-1]
            last.weight.zero_()
            last.bias.zero_()
            model.actor_target.load_state_dict(model.actor.state_dict())
    return model

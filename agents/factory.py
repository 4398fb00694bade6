"""Stable-baselines3 agents for BridgeWalk-v0: hyperparameters, envs, models.

Hyperparameters live in ``configs/agents/<algo>.yaml``, keyed by env id (rl-zoo3
style). A file holds the algorithm's constructor arguments plus these training keys:

============== ==============================================================
n_envs         walkers stepped together (one compiled call)
n_timesteps    total environment steps of a run
normalize      ``VecNormalize`` arguments (``norm_obs``, ``norm_reward``, ``clip_obs``, …)
env_kwargs     BridgeWalk-v0 config overrides
residual_init  ``zero``: the policy's last layer starts at zero, so the untrained
               agent *is* the baseline (zero residual); ``default``: SB3's init
eval           ``freq`` (env steps), ``compliances``, ``n_episodes``: periodic evaluation
checkpoint_freq env steps between checkpoints
noise_type, noise_std  (TD3) Gaussian action noise on the normalised residual
============== ==============================================================

``policy_kwargs.activation_fn`` is a name (``tanh``, ``relu``, ``elu``), never code:
nothing from a config or the command line is ``eval``-ed.
"""

from __future__ import annotations

import copy
import inspect
import math
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from bridgewalk_env.config import ConfigError, default_config_path, load_yaml
from bridgewalk_env.envs.registration import ENV_ID

from .residual import residual_start

__all__ = ["ALGOS", "TRAINING_KEYS", "load_hyperparams", "apply_overrides", "parse_overrides", "make_vec_env",
           "make_model", "algo_class"]

ALGOS = ("ppo", "sac", "td3")
TRAINING_KEYS = ("n_envs", "n_timesteps", "normalize", "env_kwargs", "residual_init", "eval", "checkpoint_freq",
                 "noise_type", "noise_std")
_EVAL_KEYS = ("freq", "compliances", "n_episodes")
_NORMALIZE_KEYS = ("norm_obs", "norm_reward", "clip_obs", "clip_reward", "gamma", "epsilon")
_ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")
_RESIDUAL_INITS = ("zero", "default")


def algo_class(algo: str) -> type:
    """The SB3 class of ``algo`` (``ppo``, ``sac``, ``td3``); ValueError listing the choices."""
    from stable_baselines3 import PPO, SAC, TD3

    classes = {"ppo": PPO, "sac": SAC, "td3": TD3}
    if algo not in classes:
        raise ValueError(f"unknown algorithm {algo!r}; valid: {', '.join(ALGOS)}")
    return classes[algo]


def _algo_keys(algo: str) -> set[str]:
    params = inspect.signature(algo_class(algo).__init__).parameters
    return {k for k in params if k not in ("self", "env", "kwargs", "args")}


def load_hyperparams(algo: str, config: str | Path | Mapping[str, Any] | None = None,
                     env_id: str = ENV_ID) -> dict[str, Any]:
    """The validated hyperparameters of ``algo`` for ``env_id``.

    Parameters
    ----------
    algo : {"ppo", "sac", "td3"}
    config : path or mapping, optional
        A YAML file in the format of ``configs/agents/<algo>.yaml`` (default: that file).
    env_id : str

    Raises
    ------
    ValueError
        Unknown algorithm, missing env id, unknown or invalid key (the message lists the
        valid choices).
    """
    algo_class(algo)
    if config is None:
        data = load_yaml(default_config_path("agents", f"{algo}.yaml"))
    elif isinstance(config, Mapping):
        data = dict(config)
    else:
        data = load_yaml(config)
    if env_id in data:
        data = data[env_id]
    elif any(k in data for k in TRAINING_KEYS):
        pass  # a flat file (e.g. a run directory's config.yml)
    else:
        raise ConfigError(f"{config or f'{algo}.yaml'}: no section {env_id!r}; sections: {', '.join(map(str, data))}")
    hp = copy.deepcopy(dict(data))
    validate(algo, hp)
    return hp


def validate(algo: str, hp: Mapping[str, Any]) -> None:
    """Raise ConfigError on an unknown key or a bad training value of ``hp``."""
    valid = _algo_keys(algo) | set(TRAINING_KEYS)
    unknown = sorted(set(hp) - valid)
    if unknown:
        raise ConfigError(f"unknown {algo} hyperparameter(s) {', '.join(unknown)}; valid: {', '.join(sorted(valid))}")
    for key in ("n_envs", "n_timesteps", "checkpoint_freq"):
        if key in hp:
            _check_count(key, hp[key])
    if hp.get("residual_init", "zero") not in _RESIDUAL_INITS:
        raise ConfigError(f"residual_init must be one of {', '.join(_RESIDUAL_INITS)}, got {hp['residual_init']!r}")
    for name, keys in (("eval", _EVAL_KEYS), ("normalize", _NORMALIZE_KEYS)):
        sub = hp.get(name) or {}
        if not isinstance(sub, Mapping):
            raise ConfigError(f"{name} must be a mapping, got {sub!r}")
        bad = sorted(set(sub) - set(keys))
        if bad:
            raise ConfigError(f"unknown {name} key(s) {', '.join(bad)}; valid: {', '.join(keys)}")
    _check_eval(hp.get("eval") or {})
    for key, value in (hp.get("normalize") or {}).items():
        ok = isinstance(value, bool) if key in ("norm_obs", "norm_reward") else _is_positive_number(value)
        if not ok:
            kind = "true or false" if key in ("norm_obs", "norm_reward") else "a number > 0"
            raise ConfigError(f"normalize.{key} must be {kind}, got {value!r}")
    if not isinstance(hp.get("policy_kwargs") or {}, Mapping):
        raise ConfigError(f"policy_kwargs must be a mapping, got {hp['policy_kwargs']!r}")
    act = (hp.get("policy_kwargs") or {}).get("activation_fn")
    if act is not None and act not in _ACTIVATIONS:
        raise ConfigError(f"policy_kwargs.activation_fn must be one of {', '.join(_ACTIVATIONS)}, got {act!r}")
    if "noise_type" in hp and hp["noise_type"] not in ("normal", None):
        raise ConfigError(f"noise_type must be 'normal' or null, got {hp['noise_type']!r}")


def _is_positive_number(value: Any) -> bool:
    try:
        return not isinstance(value, bool) and math.isfinite(float(value)) and float(value) > 0
    except (TypeError, ValueError):
        return False


def _check_count(key: str, value: Any) -> int:
    """``value`` (an int, or a float / YAML string such as ``1.5e6``) as a positive int; else ConfigError."""
    if not _is_positive_number(value) or float(value) != int(float(value)):
        raise ConfigError(f"{key} must be a positive integer, got {value!r}")
    return int(float(value))


def _check_eval(ev: Mapping[str, Any]) -> None:
    """The ``eval`` section: checked here, not at the first evaluation 100 000 steps into a run."""
    from bridgewalk_env.bridge.compliance import check_compliance

    for key in ("freq", "n_episodes"):
        if key in ev:
            _check_count(f"eval.{key}", ev[key])
    cs = ev.get("compliances")
    if cs is None:
        return
    if isinstance(cs, (str, bytes)) or not isinstance(cs, Sequence):
        raise ConfigError(f"eval.compliances must be a list of compliances, got {cs!r}")
    for c in cs:
        check_compliance(c, "eval.compliances")


def parse_overrides(items: Sequence[str]) -> dict[str, Any]:
    """``["a=1", "b.c=[1, 2]"]`` → ``{"a": 1, "b.c": [1, 2]}``; values parsed as YAML (safe), never eval."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ValueError(f"override {item!r} must look like key=value (e.g. n_steps=512)")
        try:
            out[key] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise ValueError(f"override {item!r}: value is not valid YAML ({exc})") from None
    return out


def apply_overrides(algo: str, hp: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    """``hp`` with dotted-key ``overrides`` applied, validated again."""
    out = copy.deepcopy(dict(hp))
    for key, value in overrides.items():
        parts = key.split(".")
        node = out
        for p in parts[:-1]:
            sub = node.get(p)
            if sub is None:
                sub = node[p] = {}
            if not isinstance(sub, dict):
                raise ConfigError(f"override {key}: {p} is not a mapping")
            node = sub
        node[parts[-1]] = value
    validate(algo, out)
    return out


# --------------------------------------------------------------------------- envs
def make_vec_env(n_envs: int, seed: int, env_kwargs: Mapping[str, Any] | None = None,
                 normalize: Mapping[str, Any] | None = None, gamma: float = 0.99, training: bool = True) -> Any:
    """BridgeWalk-v0 walkers for SB3: native vector env → ``VecMonitor`` → ``VecNormalize``.

    Returns
    -------
    VecNormalize (or VecMonitor when ``normalize`` is empty/None)
    """
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from .vec_env import BridgeWalkVecEnv

    venv = BridgeWalkVecEnv(int(n_envs), **dict(env_kwargs or {}))
    venv.seed(int(seed))
    venv = VecMonitor(venv, info_keywords=("is_success", "compliance"))
    if normalize:
        kw = {"gamma": gamma, **dict(normalize)}
        venv = VecNormalize(venv, training=training, **kw)
    return venv


# --------------------------------------------------------------------------- models
def _policy_kwargs(pk: Mapping[str, Any] | None) -> dict[str, Any]:
    import torch.nn as nn

    pk = dict(pk or {})
    acts = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU}
    if "activation_fn" in pk:
        pk["activation_fn"] = acts[pk["activation_fn"]]
    return pk


def make_model(algo: str, env, hp: Mapping[str, Any], seed: int, device: str = "cpu",
               tensorboard_log: str | None = None, verbose: int = 0) -> Any:
    """A new SB3 model of ``algo`` on ``env`` with the residual-friendly start of ``hp``
    (``residual_init: zero``: :func:`agents.residual.residual_start`)."""
    cls = algo_class(algo)
    kwargs = {k: v for k, v in hp.items() if k not in TRAINING_KEYS}
    kwargs["policy_kwargs"] = _policy_kwargs(kwargs.get("policy_kwargs"))
    if "learning_rate" in kwargs:
        kwargs["learning_rate"] = float(kwargs["learning_rate"])
    if algo == "td3" and hp.get("noise_type") == "normal":
        from stable_baselines3.common.noise import NormalActionNoise

        n = env.action_space.shape[0]
        kwargs["action_noise"] = NormalActionNoise(np.zeros(n), float(hp.get("noise_std", 0.1)) * np.ones(n))
    for key in ("buffer_size", "learning_starts", "n_steps", "batch_size", "train_freq", "gradient_steps"):
        if key in kwargs and isinstance(kwargs[key], float):
            kwargs[key] = int(kwargs[key])
    model = cls(env=env, seed=int(seed), device=device, tensorboard_log=tensorboard_log, verbose=verbose, **kwargs)
    if hp.get("residual_init", "zero") == "zero":
        # the one residual-friendly start (agents.residual); the spread SB3 already built
        # from policy_kwargs.log_std_init is set to the same value (SAC: its log_std layer)
        residual_start(model, log_std_init=(hp.get("policy_kwargs") or {}).get("log_std_init"))
    return model

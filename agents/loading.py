"""Load a trained policy (SB3 zip + VecNormalize statistics) as a controller, with clear errors.

A model file that is missing, not an SB3 zip, or trained on another observation layout
raises ``ValueError`` naming the file and what is wrong, before any episode runs.
"""

from __future__ import annotations

import json
import pickle
import re
import zipfile
from pathlib import Path
from typing import Any

from .evaluation import LearnedController
from .factory import ALGOS

__all__ = ["load_controller", "vecnormalize_path_for", "model_algo", "training_env_kwargs"]



def vecnormalize_path_for(model_path: Path) -> Path:
    """The statistics file saved beside a model by :mod:`agents.training`.

    ``model.zip`` → ``vecnormalize.pkl``; ``best_model.zip`` → ``best_vecnormalize.pkl``;
    ``checkpoints/model_<n>_steps.zip`` → ``checkpoints/model_vecnormalize_<n>_steps.pkl``;
    ``<name>.zip`` → ``<name>_vecnormalize.pkl`` otherwise.
    """
    p = Path(model_path)
    if p.name == "model.zip":
        return p.with_name("vecnormalize.pkl")
    if p.name == "best_model.zip":
        return p.with_name("best_vecnormalize.pkl")
    m = re.fullmatch(r"(.*)_(\d+)_steps\.zip", p.name)
    if m:
        return p.with_name(f"{m.group(1)}_vecnormalize_{m.group(2)}_steps.pkl")
    return p.with_name(p.stem + "_vecnormalize.pkl")


def training_env_kwargs(model_path: str | Path) -> dict[str, Any]:
    """The env overrides (``env_kwargs``) a model was trained with, from its run's config.

    Looks for ``config.yml`` beside the model (a run directory), one folder up (a
    checkpoint) or ``training_config.yml`` beside it (``pretrained/``); ``{}`` (the default
    env) if there is none.
    """
    import yaml

    p = Path(model_path)
    for cfg in (p.with_name("config.yml"), p.parent.parent / "config.yml", p.with_name("training_config.yml")):
        if cfg.is_file():
            try:
                data = yaml.safe_load(cfg.read_text()) or {}
            except yaml.YAMLError as exc:
                raise ValueError(f"training config {str(cfg)!r} is not valid YAML ({exc})") from None
            kw = data.get("env_kwargs") or {}
            if not isinstance(kw, dict):
                raise ValueError(f"training config {str(cfg)!r}: env_kwargs must be a mapping, got {kw!r}")
            return dict(kw)
    return {}


def model_algo(path: Path) -> str:
    """``ppo``/``sac``/``td3`` of an SB3 model zip, read from its ``data`` entry."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"model file {str(path)!r} does not exist")
    try:
        with zipfile.ZipFile(path) as z:
            data = json.loads(z.read("data"))
    except (zipfile.BadZipFile, KeyError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"model file {str(path)!r} is not a stable-baselines3 model zip ({exc})") from None
    # the saved hyperparameters tell the algorithms apart (PPO's policy class is SB3's generic one)
    for algo, key in (("ppo", "clip_range"), ("td3", "target_policy_noise"), ("sac", "target_entropy")):
        if key in data:
            return algo
    raise ValueError(f"model file {str(path)!r} is not a PPO, SAC or TD3 model (supported: {', '.join(ALGOS)})")


def load_controller(model_path: str | Path, vecnormalize_path: str | Path | None = None,
                    privileged: bool = False, device: str = "cpu", name: str = "learned") -> LearnedController:
    """A trained model as a controller on raw BridgeWalk-v0 observations.

    Parameters
    ----------
    model_path : path
        SB3 ``.zip`` of PPO, SAC or TD3.
    vecnormalize_path : path or "none", optional
        Its ``VecNormalize`` statistics (default: :func:`vecnormalize_path_for`, which must
        exist: a model evaluated without the statistics it was trained with gives a
        meaningless margin). ``"none"``: the model was trained on raw observations.
    privileged : bool
        Whether the env gives the privileged bridge block (44 entries instead of 39).

    Raises
    ------
    ValueError
        Missing or corrupt model/statistics file, or an observation layout that is not
        BridgeWalk-v0's (the message names the file and both shapes).
    """
    from bridgewalk_env.envs.vector_kernel import OBS_BASE, OBS_PRIVILEGED

    from .factory import algo_class

    path = Path(model_path)
    algo = model_algo(path)
    try:
        model = algo_class(algo).load(path, device=device)
    except Exception as exc:
        raise ValueError(f"model file {str(path)!r} could not be loaded as {algo} ({type(exc).__name__}: {exc})") \
            from None
    expected = (OBS_PRIVILEGED if privileged else OBS_BASE,)
    got = tuple(model.observation_space.shape)
    if got != expected:
        raise ValueError(f"model file {str(path)!r} was trained on observations of shape {got}; BridgeWalk-v0 "
                         f"(privileged={privileged}) gives {expected}")
    if tuple(model.action_space.shape) != (6,):
        raise ValueError(f"model file {str(path)!r} has actions of shape {model.action_space.shape}, expected (6,)")
    if isinstance(vecnormalize_path, str) and vecnormalize_path.lower() == "none":
        return LearnedController(model, name=name)
    vn_path = Path(vecnormalize_path) if vecnormalize_path is not None else vecnormalize_path_for(path)
    if vecnormalize_path is None and not vn_path.exists():
        raise ValueError(f"model file {str(path)!r}: no statistics file {str(vn_path)!r} beside it; give "
                         "--vecnormalize PATH, or --vecnormalize none for a model trained on raw observations")
    vn = _load_vecnormalize(vn_path)
    if not getattr(vn, "norm_obs", False):
        return LearnedController(model, name=name)
    if tuple(vn.obs_rms.mean.shape) != expected:
        raise ValueError(f"statistics file {str(vn_path)!r} has observations of shape {vn.obs_rms.mean.shape}, "
                         f"the model {expected}")
    return LearnedController(model, vn.obs_rms, vn.clip_obs, vn.epsilon, name=name)


def _load_vecnormalize(path: Path) -> Any:
    if not path.is_file():
        raise ValueError(f"statistics file {str(path)!r} does not exist")
    try:
        with open(path, "rb") as f:
            vn = pickle.load(f)  # noqa: S301 (a file the user points at, written by VecNormalize.save)
    except Exception as exc:
        raise ValueError(f"statistics file {str(path)!r} is not a VecNormalize pickle ({type(exc).__name__}: {exc})") \
            from None
    if not hasattr(vn, "obs_rms"):
        raise ValueError(f"statistics file {str(path)!r} holds a {type(vn).__name__}, not VecNormalize statistics")
    return vn

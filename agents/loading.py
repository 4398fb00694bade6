"""Load a trained policy (SB3 zip + VecNormalize statistics, a run directory, or any
``module:function`` callable) as a controller, with clear errors.

A model file that is missing, not an SB3 zip, or trained on another observation layout, a
folder that is not a complete run directory, or a ``module:function`` that does not
import, is not callable or answers with the wrong shape raises ``ValueError`` naming it
and what is wrong, before any episode runs.
"""

from __future__ import annotations

import json
import pickle
import re
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .evaluation import LearnedController
from .factory import ALGOS

__all__ = ["load_controller", "vecnormalize_path_for", "model_algo", "training_env_kwargs", "RunInfo",
           "check_run_dir", "check_runs", "CallablePolicy", "import_policy", "pretrained_runs"]


def pretrained_runs(directory: str | Path) -> list[Path]:
    """The shipped run directories ``<directory>/ppo_s<seed>`` (``pretrained/`` of the checkout:
    one ``train.py`` run directory per training seed, made by ``python train.py --algo ppo
    --seeds 0 1 2 3 4``), by seed. Seed 0's ``best_model.zip`` is the default run's policy."""
    runs = [p for p in Path(directory).glob("ppo_s*") if p.is_dir() and p.name[5:].isdigit()]
    return sorted(runs, key=lambda p: int(p.name[5:]))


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

    Looks for ``config.yml`` beside the model (a run directory, as ``pretrained/ppo_s*``)
    or one folder up (a checkpoint); ``{}`` (the default env) if there is none.
    """
    import yaml

    p = Path(model_path)
    for cfg in (p.with_name("config.yml"), p.parent.parent / "config.yml"):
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


# --------------------------------------------------------------------------- run directories
#: what makes a folder a run directory of :mod:`agents.training`
RUN_FILES = ("config.yml", "args.yml")


@dataclass(frozen=True)
class RunInfo:
    """A checked run directory: where its policy is and how it was trained."""

    path: Path
    algo: str
    seed: int
    model: Path
    """``best_model.zip`` if the run kept one, else the final ``model.zip``."""
    env_kwargs: dict[str, Any]


def check_run_dir(run_dir: str | Path) -> RunInfo:
    """A run directory's algorithm, seed, model file and env, without loading the model.

    Raises
    ------
    ValueError
        Not a directory, no ``config.yml`` / ``args.yml`` (not a run directory), no
        ``best_model.zip`` or ``model.zip`` (an unfinished run), or unreadable files; the
        message names the folder and what is missing.
    """
    import yaml

    p = Path(run_dir)
    if not p.is_dir():
        raise ValueError(f"--runs {str(p)!r}: not a directory")
    missing = [f for f in RUN_FILES if not (p / f).is_file()]
    if missing:
        raise ValueError(f"--runs {str(p)!r}: not a run directory of train.py (no {', '.join(missing)})")
    try:
        args = yaml.safe_load((p / "args.yml").read_text()) or {}
    except yaml.YAMLError as exc:
        raise ValueError(f"--runs {str(p)!r}: args.yml is not valid YAML ({exc})") from None
    algo, seed = args.get("algo"), args.get("seed")
    if algo not in ALGOS or isinstance(seed, bool) or not isinstance(seed, int):
        raise ValueError(f"--runs {str(p)!r}: args.yml must name algo (one of {', '.join(ALGOS)}) and an integer "
                         f"seed, got algo={algo!r}, seed={seed!r}")
    model = next((p / m for m in ("best_model.zip", "model.zip") if (p / m).is_file()), None)
    if model is None:
        raise ValueError(f"--runs {str(p)!r}: no best_model.zip or model.zip (an unfinished run: "
                         f"python train.py --resume {p})")
    return RunInfo(p, algo, int(seed), model, training_env_kwargs(model))


def check_runs(run_dirs) -> list[RunInfo]:
    """:func:`check_run_dir` for each; also refuses a folder given twice, two runs of one
    algorithm with the same seed (they would count twice) and runs trained on different envs."""
    infos = [check_run_dir(d) for d in run_dirs]
    seen: dict[Any, Path] = {}
    for info in infos:
        for key, what in (((info.path.resolve(),), "given twice"), ((info.algo, info.seed), "the same seed")):
            if key in seen:
                raise ValueError(f"--runs {str(seen[key])!r} and {str(info.path)!r}: {what} "
                                 f"({info.algo}, seed {info.seed}); give each seed's run once")
            seen[key] = info.path
    if infos and any(i.env_kwargs != infos[0].env_kwargs for i in infos):
        envs = "; ".join(f"{i.path}: {i.env_kwargs}" for i in infos)
        raise ValueError(f"--runs: the runs were trained on different envs (env_kwargs {envs}); evaluate them apart")
    return infos


# --------------------------------------------------------------------------- module:function
class CallablePolicy:
    """Any callable ``obs (obs_dim,) -> action (6,)`` as a controller (SB3's ``predict`` on a batch).

    The function is called once per observation row; every answer is checked (shape (6,),
    finite) and a wrong one raises ``ValueError`` naming the function.
    """

    def __init__(self, function: Callable[[np.ndarray], Any], name: str):
        self.function = function
        self.name = name

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        try:
            a = np.asarray(self.function(obs), dtype=np.float64)
        except Exception as exc:
            raise ValueError(f"--policy {self.name}: calling it on an observation of shape {np.shape(obs)} raised "
                             f"{type(exc).__name__}: {exc}") from exc
        if a.shape != (6,):
            raise ValueError(f"--policy {self.name}: returned an action of shape {a.shape}; it must return shape (6,) "
                             "(hip, knee, ankle right, then left, in [-1, 1])")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"--policy {self.name}: returned a non-finite action {a.tolist()}")
        return a

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, None]:
        """Actions ``(n, 6)`` for observations ``(n, obs_dim)``."""
        obs = np.asarray(observation)
        return np.stack([self(o) for o in obs.reshape(-1, obs.shape[-1])]), None


def import_policy(spec: str, obs_dim: int = 0) -> CallablePolicy:
    """``module:function`` (``module`` importable, e.g. ``my_pkg.policies``, or a ``.py`` path) as a controller.

    With ``obs_dim`` > 0 the function is tried once on a zero observation of that size, so a
    wrong shape or a non-finite answer is refused before any episode runs.

    Raises
    ------
    ValueError
        Not of the form ``module:function``, a module that does not import, no such
        attribute, not callable, or a wrong first answer; the message names ``spec``.
    """
    import importlib
    import importlib.util

    if not isinstance(spec, str) or spec.count(":") != 1 or not all(spec.split(":")):
        raise ValueError(f"--policy {spec!r}: expected module:function (e.g. my_policies:zero)")
    module_name, attr = spec.split(":")
    try:
        if module_name.endswith(".py"):
            path = Path(module_name)
            if not path.is_file():
                raise FileNotFoundError(f"no file {module_name}")
            loader_spec = importlib.util.spec_from_file_location(path.stem, path)
            module = importlib.util.module_from_spec(loader_spec)
            loader_spec.loader.exec_module(module)
        else:
            module = importlib.import_module(module_name)
    except Exception as exc:  # any import failure is the user's module's
        raise ValueError(f"--policy {spec!r}: module {module_name!r} does not import "
                         f"({type(exc).__name__}: {exc})") from None
    function = module
    for part in attr.split("."):
        if not hasattr(function, part):
            raise ValueError(f"--policy {spec!r}: module {module_name!r} has no attribute {attr!r}")
        function = getattr(function, part)
    if not callable(function):
        raise ValueError(f"--policy {spec!r}: {attr!r} is a {type(function).__name__}, not callable")
    policy = CallablePolicy(function, spec)
    if obs_dim:
        policy(np.zeros(int(obs_dim), dtype=np.float32))
    return policy

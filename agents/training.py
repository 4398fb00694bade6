"""Training runs: a run directory per run, checkpoints, resume after a crash.

A run directory ``<log_dir>/<algo>_<k>`` (``k`` the next free number: nothing is ever
overwritten), or ``<log_dir>/<algo>_s<seed>`` for the seeded protocol (:func:`train_seeds`:
``train.py --seeds 0 1 2 3 4``; an existing one is refused unless ``overwrite``) holds

==========================  ===================================================
config.yml                  the resolved hyperparameters (file + overrides)
args.yml                    the command-line arguments
command.txt                 the command lines that made and resumed the run
metadata.json               seed, package version, git commit, library versions, time
checkpoints/                ``model_<steps>_steps.zip`` + ``model_vecnormalize_<steps>_steps.pkl``
                            (+ the replay buffer for SAC/TD3) every ``checkpoint_freq`` steps
evaluations.json            periodic evaluations at fixed compliances
best_model.zip              best policy by those evaluations, + ``best_vecnormalize.pkl``
model.zip, vecnormalize.pkl the final policy and its observation statistics
tb/                         TensorBoard logs
report.json                 timesteps, wall time, last and best evaluation
==========================  ===================================================

A run killed at any moment (even SIGKILL) resumes from its newest complete checkpoint
with :func:`resume`, losing at most one checkpoint interval.
"""

from __future__ import annotations

import json
import re
import shlex
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

from bridgewalk_env.io import atomic_path, write_json

from .factory import ALGOS, algo_class, apply_overrides, load_hyperparams, make_model, make_vec_env, validate

__all__ = ["TrainArgs", "train", "train_seeds", "check_seeds", "seed_run_dir", "resume", "new_run_dir",
           "latest_checkpoint"]

_CKPT = re.compile(r"model_(\d+)_steps\.zip$")


@dataclass
class TrainArgs:
    """The arguments of a training run (``train.py``'s options)."""

    algo: str = "ppo"
    config: str | None = None
    total_timesteps: int | None = None
    n_envs: int | None = None
    seed: int = 0
    device: str = "cpu"
    log_dir: str = "runs"
    overrides: dict[str, Any] = field(default_factory=dict)
    progress_bar: bool = False
    verbose: int = 0
    threads: int = 1
    """torch threads. 1 by default: the env steps on the same core, and on a 2-core
    machine a second torch thread contends with it (small matrix products ran 40x slower)."""

    def __post_init__(self) -> None:
        if self.algo not in ALGOS:
            raise ValueError(f"unknown algorithm {self.algo!r}; valid: {', '.join(ALGOS)}")
        for name in ("total_timesteps", "n_envs"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        if int(self.threads) != self.threads or self.threads < 1:
            raise ValueError(f"threads must be a positive integer, got {self.threads!r}")
        if int(self.seed) != self.seed or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")


def resolve_hyperparams(args: TrainArgs) -> dict[str, Any]:
    """The run's hyperparameters: config file, then ``key=value`` overrides, then options."""
    hp = load_hyperparams(args.algo, args.config)
    hp = apply_overrides(args.algo, hp, args.overrides)
    if args.n_envs is not None:
        hp["n_envs"] = int(args.n_envs)
    if args.total_timesteps is not None:
        hp["n_timesteps"] = int(args.total_timesteps)
    hp["n_timesteps"] = int(float(hp["n_timesteps"]))
    validate(args.algo, hp)
    return hp


def new_run_dir(log_dir: str | Path, algo: str) -> Path:
    """Create ``<log_dir>/<algo>_<k>`` with the next free ``k`` (never an existing folder)."""
    root = Path(log_dir)
    root.mkdir(parents=True, exist_ok=True)
    k = 1 + max([int(m.group(1)) for p in root.iterdir() if (m := re.fullmatch(rf"{algo}_(\d+)", p.name))],
                default=0)
    while True:
        path = root / f"{algo}_{k}"
        try:
            path.mkdir()
            return path
        except FileExistsError:  # another run took it meanwhile
            k += 1


def _write_yaml(path: Path, data: Any) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(yaml.safe_dump(data, sort_keys=False))


def _append_command(run_dir: Path) -> None:
    with open(run_dir / "command.txt", "a") as f:
        f.write(shlex.join([Path(sys.executable).name, *sys.argv]) + "\n")


def _write_metadata(run_dir: Path, args: TrainArgs) -> None:
    import torch

    from .report import metadata

    write_json(run_dir / "metadata.json", {**metadata(), "algo": args.algo, "seed": int(args.seed),
                                           "torch_threads": int(torch.get_num_threads())})


def _callbacks(run_dir: Path, hp: dict[str, Any], algo: str):
    from stable_baselines3.common.callbacks import CallbackList, CheckpointCallback

    from .callbacks import ComplianceEvalCallback

    n_envs = int(hp["n_envs"])
    ckpt = CheckpointCallback(save_freq=max(int(float(hp.get("checkpoint_freq", 100_000))) // n_envs, 1),
                              save_path=str(run_dir / "checkpoints"), name_prefix="model",
                              save_replay_buffer=algo != "ppo", save_vecnormalize=True)
    ev = hp.get("eval") or {}
    cbs = [ckpt]
    if ev.get("compliances"):
        cbs.append(ComplianceEvalCallback(run_dir, ev["compliances"], int(ev.get("n_episodes", 4)),
                                          int(float(ev.get("freq", 100_000))), env_kwargs=hp.get("env_kwargs")))
    return CallbackList(cbs)


def _learn(model, run_dir: Path, hp: dict[str, Any], algo: str, total: int, progress_bar: bool,
           reset: bool) -> None:
    from .callbacks import save_model

    t0 = time.perf_counter()
    steps0 = model.num_timesteps
    remaining = max(total - model.num_timesteps, 0)
    if remaining:
        model.learn(remaining, callback=_callbacks(run_dir, hp, algo), progress_bar=progress_bar,
                    tb_log_name="tb", reset_num_timesteps=reset)
    save_model(model, run_dir / "model.zip", run_dir / "vecnormalize.pkl")
    wall = time.perf_counter() - t0
    evals = json.loads((run_dir / "evaluations.json").read_text()) if (run_dir / "evaluations.json").exists() else []
    prev = json.loads((run_dir / "report.json").read_text()) if (run_dir / "report.json").exists() else {}
    sessions = list(prev.get("sessions", [])) + [
        {"start_timesteps": int(steps0), "end_timesteps": int(model.num_timesteps), "wall_time_s": wall,
         "steps_per_second": (model.num_timesteps - steps0) / max(wall, 1e-9)}]
    write_json(run_dir / "report.json", {
        "algo": algo, "timesteps": int(model.num_timesteps), "target_timesteps": int(total),
        "wall_time_s": sum(x["wall_time_s"] for x in sessions),
        "sessions": sessions,
        "last_evaluation": evals[-1] if evals else None,
        "best_evaluation": max(evals, key=lambda e: (e["success_rate"], e["distance_mean"])) if evals else None,
        "model": "model.zip", "vecnormalize": "vecnormalize.pkl",
        "best_model": "best_model.zip" if (run_dir / "best_model.zip").exists() else None,
    })


def _set_threads(n: int) -> None:
    import torch

    torch.set_num_threads(int(n))


def seed_run_dir(log_dir: str | Path, algo: str, seed: int) -> Path:
    """The run directory of one seed of the protocol: ``<log_dir>/<algo>_s<seed>``."""
    return Path(log_dir) / f"{algo}_s{int(seed)}"


def check_seeds(seeds: Sequence[int], log_dir: str | Path, algo: str, overwrite: bool = False) -> list[Path]:
    """The run directories of ``seeds``, checked before any training starts.

    Raises
    ------
    ValueError
        No seeds, a seed that is not a non-negative integer, a seed given twice, or a run
        directory that exists (unless ``overwrite``; then only a run directory of
        train.py, with its config.yml and args.yml, may be replaced, never another folder).
    """
    seeds = list(seeds)
    if not seeds:
        raise ValueError("--seeds needs at least one seed")
    bad = [s for s in seeds if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0]
    if bad:
        raise ValueError(f"--seeds must be non-negative integers, got {', '.join(map(repr, bad))}")
    dup = sorted({int(s) for s in seeds if seeds.count(s) > 1})
    if dup:
        raise ValueError(f"--seeds lists {', '.join(map(str, dup))} more than once; give each seed once")
    dirs = [seed_run_dir(log_dir, algo, s) for s in seeds]
    existing = [d for d in dirs if d.exists()]
    if existing and not overwrite:
        raise ValueError(f"run director{'ies' if len(existing) > 1 else 'y'} {', '.join(map(str, existing))} "
                         "already exist; pass --overwrite to replace them, or choose another --log-dir")
    foreign = [d for d in existing if not all((d / f).is_file() for f in ("config.yml", "args.yml"))]
    if foreign:
        raise ValueError(f"{', '.join(map(str, foreign))} exist and are not run directories of train.py; "
                         "--overwrite replaces only run directories: move them away")
    return dirs


def train_seeds(args: TrainArgs, seeds: Sequence[int], overwrite: bool = False,
                ray: str | None = None) -> list[Path]:
    """One run per seed, ``<log_dir>/<algo>_s<seed>``; returns their directories.

    Everything is checked before the first run starts (the seeds and directories by
    :func:`check_seeds`, the hyperparameters by :func:`resolve_hyperparams`); with
    ``overwrite`` an existing run directory is removed just before its seed trains.

    Parameters
    ----------
    args : TrainArgs
        The settings of every run (its ``seed`` is replaced by each seed's).
    seeds : sequence of int
        Distinct non-negative training seeds.
    overwrite : bool
        Replace existing run directories of these seeds (only run directories of train.py).
    ray : str, optional
        None: the seeds train here, one after the other. Else a Ray address
        (:func:`bridgewalk_env.distributed.ray_session`: ``"local"``, ``"auto"``,
        ``HOST:PORT``): each seed is one Ray task (one CPU), the same run directory with the
        same files; an unreachable address is refused after the checks, before any run
        starts. On a cluster ``log_dir`` must be a folder every node sees at the same path.
    """
    import shutil
    from dataclasses import replace

    dirs = check_seeds(seeds, args.log_dir, args.algo, overwrite)
    resolve_hyperparams(args)
    tasks = [(replace(args, seed=int(seed)), run_dir) for seed, run_dir in zip(seeds, dirs)]
    if ray is None:
        out = []
        for targs, run_dir in tasks:
            if run_dir.exists():
                shutil.rmtree(run_dir)
            out.append(train(targs, run_dir=run_dir))
        return out
    from bridgewalk_env.distributed import ray_map, ray_session

    with ray_session(ray):
        for _, run_dir in tasks:
            if run_dir.exists():
                shutil.rmtree(run_dir)
        # absolute: a worker's working directory need not be this one; the command line is
        # this process's, for command.txt and metadata.json
        command = list(sys.argv)
        ray_map(_train_remote, [(targs, run_dir.resolve(), command) for targs, run_dir in tasks])
    missing = [str(d) for d in dirs if not (d / "model.zip").is_file()]
    if missing:
        raise ValueError(f"the Ray tasks finished but {', '.join(missing)} hold no model.zip here: on a cluster "
                         "--log-dir must be a folder every node sees at the same path (a shared file system)")
    return dirs


def _train_remote(args: TrainArgs, run_dir: Path, argv: Sequence[str]) -> Path:
    """:func:`train` in a Ray worker, recording the driver's command line (``sys.argv``)."""
    saved = sys.argv
    sys.argv = list(argv)
    try:
        return train(args, run_dir=run_dir)
    finally:
        sys.argv = saved


def train(args: TrainArgs, run_dir: str | Path | None = None) -> Path:
    """Train a new run; returns its directory. Bad arguments raise before anything is written.

    ``run_dir``: the directory to create (it must not exist); default the next free
    ``<log_dir>/<algo>_<k>``.
    """
    hp = resolve_hyperparams(args)
    _set_threads(args.threads)
    # the env first: it checks env_kwargs, and a refused value must leave no run directory
    env = make_vec_env(hp["n_envs"], args.seed, hp.get("env_kwargs"), hp.get("normalize"), hp.get("gamma", 0.99))
    # then the model: SB3 refuses bad constructor values (n_steps=abc, ...) before any file exists
    try:
        model = make_model(args.algo, env, hp, args.seed, args.device, None, args.verbose)
    except (TypeError, ValueError, AssertionError) as exc:
        env.close()
        raise ValueError(f"the {args.algo} hyperparameters were refused: {type(exc).__name__}: {exc}") from None
    if run_dir is None:
        run_dir = new_run_dir(args.log_dir, args.algo)
    else:
        run_dir = Path(run_dir)
        run_dir.parent.mkdir(parents=True, exist_ok=True)
        run_dir.mkdir()
    model.tensorboard_log = str(run_dir / "tb")  # what make_model(..., tensorboard_log) would have set
    _write_yaml(run_dir / "config.yml", hp)
    _write_yaml(run_dir / "args.yml", {**asdict(args), "overrides": dict(args.overrides)})
    _append_command(run_dir)
    _write_metadata(run_dir, args)
    _learn(model, run_dir, hp, args.algo, hp["n_timesteps"], args.progress_bar, reset=True)
    env.close()
    return run_dir


def latest_checkpoint(run_dir: str | Path) -> list[tuple[int, Path]]:
    """Checkpoints of a run, newest first: ``[(steps, model_path), …]``."""
    d = Path(run_dir) / "checkpoints"
    found = [(int(m.group(1)), p) for p in d.glob("model_*_steps.zip") if (m := _CKPT.search(p.name))] \
        if d.is_dir() else []
    return sorted(found, reverse=True)


def resume(run_dir: str | Path, progress_bar: bool = False, device: str | None = None) -> Path:
    """Continue a run from its newest loadable checkpoint to its target step count.

    Raises
    ------
    ValueError
        If ``run_dir`` is not a run directory, is already complete (it has its final
        ``model.zip``: resuming would train its tail again and overwrite it) or holds no
        loadable checkpoint.
    """
    from stable_baselines3.common.vec_env import VecNormalize

    run_dir = Path(run_dir)
    for name in ("config.yml", "args.yml"):
        if not (run_dir / name).is_file():
            raise ValueError(f"--resume {run_dir}: not a run directory (no {name})")
    if (run_dir / "model.zip").exists():
        raise ValueError(f"--resume {run_dir}: the run is complete (model.zip exists); start a new run instead")
    args = yaml.safe_load((run_dir / "args.yml").read_text())
    algo = args["algo"]
    hp = load_hyperparams(algo, run_dir / "config.yml")
    device = device or args.get("device", "cpu")
    _set_threads(int(args.get("threads", 1)))
    errors = []
    for steps, path in latest_checkpoint(run_dir):
        vn_path = path.parent / f"model_vecnormalize_{steps}_steps.pkl"
        rb_path = path.parent / f"model_replay_buffer_{steps}_steps.pkl"
        try:
            env = make_vec_env(hp["n_envs"], int(args["seed"]) + steps, hp.get("env_kwargs"), None)
            if hp.get("normalize"):
                env = VecNormalize.load(str(vn_path), env)
                env.training = True
            model = algo_class(algo).load(path, env=env, device=device,
                                          tensorboard_log=str(run_dir / "tb"))
            if algo != "ppo":
                model.load_replay_buffer(rb_path)
        except Exception as exc:  # a checkpoint cut short by the kill: try the one before
            errors.append(f"{path.name}: {type(exc).__name__}: {exc}")
            continue
        _append_command(run_dir)
        _learn(model, run_dir, hp, algo, int(hp["n_timesteps"]), progress_bar, reset=False)
        env.close()
        return run_dir
    raise ValueError(f"--resume {run_dir}: no loadable checkpoint" + (f" ({'; '.join(errors)})" if errors else ""))

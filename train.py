#!/usr/bin/env python
"""Train a residual policy on BridgeWalk-v0 (a thin command line over ``agents/``).

Examples
--------
python train.py --algo ppo                               # the default run (~7 min, 2 cores)
python train.py --algo sac --total-timesteps 200000 --n-envs 8 learning_rate=1e-4
python train.py --resume runs/ppo_1                      # continue a stopped or killed run
python train.py --algo ppo --seeds 0 1 2 3 4             # the protocol: runs/ppo_s0 ... runs/ppo_s4
python train.py --algo ppo --seeds 0 1 2 3 4 --ray       # the same, one Ray task per seed (pip install ".[ray]")
python train.py --algo ppo --seeds 0 1 2 3 4 --ray auto  # on the cluster started by `ray start --head`

``key=value`` arguments override hyperparameters of ``configs/agents/<algo>.yaml``
(dotted keys reach nested ones: ``policy_kwargs.log_std_init=-2``); values are read as
YAML, never evaluated as code. See ``agents/training.py`` for the run directory.
"""

from __future__ import annotations

import argparse
import sys


def parser() -> argparse.ArgumentParser:
    from agents.factory import ALGOS
    from bridgewalk_env.distributed import add_ray_option

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--algo", choices=ALGOS, default="ppo", help="RL algorithm (default: ppo)")
    p.add_argument("--config", help="hyperparameter YAML (default: configs/agents/<algo>.yaml)")
    p.add_argument("--total-timesteps", type=int, help="environment steps (default: the config's n_timesteps)")
    p.add_argument("--n-envs", type=int, help="walkers simulated together (default: the config's n_envs)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    p.add_argument("--seeds", type=int, nargs="+", metavar="SEED",
                   help="train one run per seed, LOG_DIR/<algo>_s<SEED> (distinct, >= 0; replaces --seed)")
    add_ray_option(p, "with --seeds: one Ray task per seed")
    p.add_argument("--overwrite", action="store_true",
                   help="with --seeds: replace existing run directories of those seeds (default: refused)")
    p.add_argument("--device", default="cpu", help="torch device (default: cpu)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (default: 1, the env uses the other core)")
    p.add_argument("--log-dir", default="runs", help="parent of the run directories (default: runs)")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR from its newest checkpoint")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (default: shown in a terminal)")
    p.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (0, 1, 2)")
    p.add_argument("overrides", nargs="*", metavar="key=value", help="hyperparameter overrides")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.ray is not None and "=" in args.ray:  # a bare --ray took the first key=value override
        args.overrides.insert(0, args.ray)
        args.ray = "local"
    from agents.factory import parse_overrides
    from agents.training import TrainArgs, resume, train, train_seeds
    from bridgewalk_env.distributed import RAY_ERRORS

    progress = sys.stdout.isatty() and not args.no_progress and args.ray is None
    try:
        if args.ray is not None and args.seeds is None:
            raise ValueError("--ray distributes the seeds of --seeds; a single run (or --resume) trains here")
        if args.resume:
            if args.overrides or args.config or args.seeds:
                raise ValueError("--resume continues a run with its own config; give no overrides, --config or --seeds")
            run_dir = resume(args.resume, progress_bar=progress)
        else:
            targs = TrainArgs(algo=args.algo, config=args.config, total_timesteps=args.total_timesteps,
                              n_envs=args.n_envs, seed=args.seed, device=args.device, log_dir=args.log_dir,
                              overrides=parse_overrides(args.overrides), progress_bar=progress, verbose=args.verbose,
                              threads=args.threads)
            if args.seeds is not None:
                for run_dir in train_seeds(targs, args.seeds, overwrite=args.overwrite, ray=args.ray):
                    print(f"run directory: {run_dir}", flush=True)
                return 0
            if args.overwrite:
                raise ValueError("--overwrite applies to --seeds only (a single run never overwrites: it takes "
                                 "the next free LOG_DIR/<algo>_<k>)")
            run_dir = train(targs)
    except (ValueError, FileNotFoundError, *RAY_ERRORS) as exc:
        print(f"train.py: error: {exc}", file=sys.stderr)
        return 2
    print(f"run directory: {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

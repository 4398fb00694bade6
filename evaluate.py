#!/usr/bin/env python
"""Stability margin of learned residual policies against the spline+PD baseline.

Examples
--------
python evaluate.py                                     # the shipped PPO policies: every seed in pretrained/
python evaluate.py --runs runs/ppo_s*                  # the protocol: every seed of train.py --seeds
python evaluate.py --policy my_policies:zero           # any callable obs (39,) -> action (6,)
python evaluate.py --model runs/ppo_1/best_model.zip --out results/ppo_1
python evaluate.py --model runs/ppo_1/model.zip --n-episodes 10 --n-grid 6   # quicker
python evaluate.py --runs runs/ppo_s* --ray            # one Ray task per controller (pip install ".[ray]")
python evaluate.py --runs runs/ppo_s* --ray auto       # on the cluster started by `ray start --head`

For each controller: the critical compliance (largest bridge compliance up to which it
completes >= 90 % of seeded, perturbed crossings: log grid + bisection) and its first
frequency f1, the success-rate curve over compliance, and per compliance the success rate,
steps, Hof's margin of stability, peak deck acceleration and comfort class; rigid ground
(a 100x stiffer deck) and the nominal 10 Hz bridge. Per controller also a 95 % interval:
across training seeds (--runs, one algorithm with several seeds) the IQM with a
stratified-bootstrap interval, for one policy (and the baseline) a bootstrap of its
episodes (agents/protocol.py). Writes OUT/report.json, OUT/report.csv and OUT/report.png.
Without --model/--runs/--policy the shipped policies are evaluated (the run directories
pretrained/ppo_s<seed>, as --runs) and OUT defaults to pretrained/, beside them:
pretrained/report.json is the one source of the headline numbers the docs state
(tests/test_headline_numbers.py checks them). There an existing report is refused unless
--overwrite (the policy files are never touched); any other existing non-empty OUT is
refused unless --overwrite. Every input is checked before the first episode runs.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
PRETRAINED = ROOT / "pretrained"  # the shipped run directories ppo_s<seed> and their report
DEFAULT_OUT = "results/evaluation"  # with --model, --runs, --policy or --baseline-only
REPORT_FILES = ("report.json", "report.csv", "report.png")
FLOQUET_CHOICES = ("baseline", "all", "none")


def parser() -> argparse.ArgumentParser:
    from agents.evaluation import MarginSettings
    from bridgewalk_env.cli.options import add_bridge_option, add_pedestrian_options
    from bridgewalk_env.distributed import add_ray_option

    d = MarginSettings()  # the defaults of the protocol: one source

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--model", help="an SB3 model zip, evaluated as 'learned' (default: the shipped policies, "
                                   "every seed's run directory pretrained/ppo_s*, as --runs)")
    p.add_argument("--runs", nargs="+", metavar="RUN_DIR",
                   help="run directories of train.py (e.g. runs/ppo_s*): each seed's best model; aggregated per "
                        "algorithm across seeds")
    p.add_argument("--policy", action="append", metavar="MODULE:FUNCTION",
                   help="any callable obs -> action (6,) in [-1, 1]; MODULE importable or a .py path (repeatable)")
    p.add_argument("--vecnormalize", help="its VecNormalize statistics (default: the file saved beside it)")
    p.add_argument("--out", help=f"output folder (default: {PRETRAINED.relative_to(ROOT)}/ for the shipped "
                                 f"policies, else {DEFAULT_OUT})")
    p.add_argument("--overwrite", action="store_true", help="replace the results in a non-empty --out")
    p.add_argument("--n-episodes", type=int, default=d.n_episodes,
                   help=f"episodes per compliance (default: {d.n_episodes})")
    p.add_argument("--seed", type=int, default=d.seed, help=f"first episode seed (default: {d.seed}, held out)")
    p.add_argument("--c-min", type=float, default=d.c_min, help=f"smallest compliance of the grid (default: {d.c_min:g})")
    p.add_argument("--c-max", type=float, default=d.c_max, help=f"largest compliance of the grid (default: {d.c_max:g})")
    p.add_argument("--n-grid", type=int, default=d.n_grid,
                   help=f"log grid points (default: {d.n_grid}: a factor 2 between points on [1, 1000])")
    p.add_argument("--rel-tol", type=float, default=d.rel_tol, help=f"bisection tolerance on c (default: {d.rel_tol:g})")
    p.add_argument("--threshold", type=float, default=d.threshold,
                   help=f"passing success rate (default: {d.threshold:g})")
    p.add_argument("--pacing-resonances", type=int, default=d.pacing_resonances,
                   help=f"also evaluate the bridges with f1 = k f_p, k = 1..N (default: {d.pacing_resonances}; "
                        "0: the log grid alone)")
    p.add_argument("--baseline-only", action="store_true", help="evaluate the baseline alone")
    add_pedestrian_options(p, "; with any of the three the report goes to results/evaluation by default")
    add_bridge_option(p)
    p.add_argument("--floquet", choices=FLOQUET_CHOICES, default="baseline",
                   help="whose Floquet multiplier (rigid ground, agents.stepmap) to compute: the baseline's (default), "
                        "every controller's (~10 s each; a learned policy's is not resolved at float32 observations, "
                        "docs/experiments.md) or none")
    p.add_argument("--no-floquet", action="store_const", dest="floquet", const="none", help="= --floquet none")
    p.add_argument("--workers", type=int, default=2,
                   help="processes, one controller (or seed) each (default: 2; 1: all in this process)")
    p.add_argument("--threads", type=int, default=1, help="torch threads per process (default: 1)")
    add_ray_option(p, "one Ray task per controller (or seed) instead of --workers processes, the same numbers")
    return p


def main(argv: list[str] | None = None) -> int:
    start = time.perf_counter()
    args = parser().parse_args(argv)
    from bridgewalk_env.io import check_output_dir, prepare_output_dir

    try:  # refused before anything heavy is imported or loaded
        check_counts(args)
        pedestrian(args)
        output_dir(args, check_output_dir)
    except ValueError as exc:
        print(f"evaluate.py: error: {exc}", file=sys.stderr)
        return 2
    from agents.evaluation import MarginSettings

    try:
        settings = MarginSettings(c_min=args.c_min, c_max=args.c_max, n_grid=args.n_grid, rel_tol=args.rel_tol,
                                  threshold=args.threshold, n_episodes=args.n_episodes, seed=args.seed,
                                  pacing_resonances=args.pacing_resonances)
        jobs, env_kwargs, model_path = make_jobs(args)
        if args.bridge is not None:  # the policies cross this bridge: its range, a time limit for its length
            from dataclasses import replace

            from agents.evaluation import episode_limit
            from bridgewalk_env.bridge.compliance import load_bridge

            settings.check_bridge(load_bridge(args.bridge))
            settings = replace(settings, max_episode_steps=episode_limit(env_kwargs))
    except ValueError as exc:
        print(f"evaluate.py: error: {exc}", file=sys.stderr)
        return 2
    from contextlib import nullcontext

    from bridgewalk_env.distributed import RAY_ERRORS, ray_session

    try:  # Ray connects (or is refused) before the output folder is made; run_jobs reuses the session
        with ray_session(args.ray) if args.ray is not None else nullcontext():
            out = output_dir(args, prepare_output_dir)
            return _run(args, settings, jobs, env_kwargs, model_path, out, start)
    except (ValueError, *RAY_ERRORS) as exc:
        print(f"evaluate.py: error: {exc}", file=sys.stderr)
        return 2


def _run(args: argparse.Namespace, settings, jobs, env_kwargs: dict, model_path: Path | None, out: Path,
         start: float) -> int:
    """Evaluate the checked jobs and write the report into ``out``; the exit status. The
    report's metadata records the run's wall time from ``start`` (``time.perf_counter()``
    when ``main`` began) to the report, and the processes it ran in."""
    from dataclasses import asdict

    from agents.protocol import job_dict, run_jobs
    from agents.report import controller_entries, write_report

    def done(job, res) -> None:
        crit = res["critical_compliance_lower_bound"]
        seed = "" if job.seed is None else f" seed {job.seed}"
        print(f"{job.name}{seed}: critical compliance {'none' if crit is None else f'{crit:.4g}'} "
              f"({res['search']['status']}); rigid {res['rigid']['success_rate']:.2f}, "
              f"10 Hz bridge {res['nominal']['success_rate']:.2f}", flush=True)

    processes = None if args.ray is not None else min(args.workers, len(jobs))
    where = f"{processes} process(es)" if processes is not None else f"{len(jobs)} Ray task(s) (--ray {args.ray})"
    print(f"evaluating {len(jobs)} controller(s) in {where}; the first run after an install compiles the physics "
          "kernels (about a minute)", flush=True)
    # a ValueError here (a --policy that answers badly mid-run) is reported by main
    results = run_jobs(jobs, settings, env_kwargs, with_floquet=args.floquet != "none", workers=args.workers,
                       threads=args.threads, done=done, ray=args.ray)
    controllers = controller_entries(jobs, results, (settings.c_min, settings.c_max))
    report = write_report(out, controllers, {**asdict(settings), "env_kwargs": env_kwargs},
                          {"model": str(model_path) if model_path else None,
                           "jobs": [job_dict(j) for j in jobs],
                           "wall_time_s": round(time.perf_counter() - start, 1),
                           "workers": processes,
                           "ray": args.ray})
    if report["margin_ratio"] is not None:
        print(f"margin ratio learned / baseline: {report['margin_ratio']:.2f}")
    elif report["margin_ratio_lower_bound"] is not None:
        print(f"margin ratio learned / baseline: > {report['margin_ratio_lower_bound']:.2f} "
              "(the learned policy passes the whole compliance grid)")
    for name, ratio in report.get("margin_ratios", {}).items():
        if name != "learned" and ratio is not None:
            print(f"margin ratio {name} / baseline (IQM): {ratio:.2f}")
    print(f"report: {out / 'report.json'}")
    return 0


def check_counts(args: argparse.Namespace) -> None:
    """The integer options that MarginSettings does not check."""
    for name in ("workers", "threads"):
        v = getattr(args, name)
        if v < 1:
            raise ValueError(f"--{name} must be a positive integer, got {v}")
    if args.baseline_only and (args.model or args.runs or args.policy):
        raise ValueError("--baseline-only evaluates the baseline alone; give no --model, --runs or --policy")


def make_jobs(args: argparse.Namespace):
    """The controllers to evaluate, every source checked (nothing is run): (jobs, env_kwargs, model path).

    The baseline always; then the shipped policies (no --model/--runs/--policy: every run
    directory pretrained/ppo_s<seed>, as --runs), --model as ``learned``, each --runs
    directory under its algorithm's name, each --policy as ``policy`` (``policy_2``, ... for
    more). All of them run on one env: that of the runs or the model.
    """
    from agents.loading import check_runs, import_policy, model_algo, pretrained_runs, training_env_kwargs
    from agents.protocol import Job
    from bridgewalk_env.envs.config import load_env_config
    from bridgewalk_env.envs.vector_kernel import OBS_BASE, OBS_PRIVILEGED

    run_dirs = args.runs or (pretrained_runs(PRETRAINED) if shipped(args) else [])
    if shipped(args) and not run_dirs:
        raise ValueError(f"no shipped policies: {str(PRETRAINED)!r} holds no run directory ppo_s<seed>")
    runs = check_runs(run_dirs) if run_dirs else []
    env_kwargs: dict = runs[0].env_kwargs if runs else {}
    model_path = None
    if args.model:
        model_path = Path(args.model)
        model_algo(model_path)  # an SB3 zip, or a clear error
        kw = training_env_kwargs(model_path)
        if runs and kw != env_kwargs:
            raise ValueError(f"--model {model_path} was trained on env_kwargs {kw}, the --runs on {env_kwargs}")
        env_kwargs = kw
    if pedestrian(args):  # the policies (trained on the runs' walker) walk this pedestrian instead
        env_kwargs = {**env_kwargs, "pedestrian": pedestrian(args)}
    if args.bridge is not None:  # ... and cross this bridge
        env_kwargs = {**env_kwargs, "bridge": str(args.bridge)}
    privileged = bool(load_env_config(None, **env_kwargs).privileged)
    learned_floquet = args.floquet == "all"
    jobs = [Job("baseline", "baseline", privileged=privileged)]
    if model_path is not None:
        from agents.loading import load_controller

        load_controller(model_path, args.vecnormalize, privileged=privileged)  # the statistics, the shapes
        jobs.append(Job("learned", "model", str(model_path), args.vecnormalize, privileged=privileged,
                        floquet=learned_floquet))
    for run in runs:
        load_controller_checked(run, privileged)
        jobs.append(Job(run.algo, "model", str(run.model), None, run.seed, privileged, learned_floquet))
    for k, spec in enumerate(args.policy or []):
        import_policy(spec, OBS_PRIVILEGED if privileged else OBS_BASE)
        jobs.append(Job("policy" if k == 0 else f"policy_{k + 1}", "policy", spec, privileged=privileged,
                        floquet=learned_floquet))
    return jobs, env_kwargs, model_path


def load_controller_checked(run, privileged: bool) -> None:
    """A run's model loads with its statistics and fits the env (else ValueError naming the run)."""
    from agents.loading import load_controller

    try:
        load_controller(run.model, None, privileged=privileged)
    except ValueError as exc:
        raise ValueError(f"--runs {str(run.path)!r}: {exc}") from None


def pedestrian(args: argparse.Namespace) -> dict:
    """The pedestrian of --mass --height --pace (the keys given), validated; {} for none."""
    from bridgewalk_env.cli.options import pedestrian_options

    return pedestrian_options(args)


def shipped(args: argparse.Namespace) -> bool:
    """No --model, --runs, --policy or --baseline-only: the shipped policies are evaluated."""
    return not (args.model or args.baseline_only or args.runs or args.policy)


def output_dir(args: argparse.Namespace, prepare_output_dir) -> Path:
    """The report folder: pretrained/ for the shipped policies, else --out or results/evaluation.

    pretrained/ holds the policy files, so there only an existing report is refused (unless
    --overwrite) and nothing but the report files is ever written or replaced.
    """
    if args.out is None:
        args.out = str(PRETRAINED) if shipped(args) and not pedestrian(args) and args.bridge is None else DEFAULT_OUT
    out = Path(args.out)
    if out.resolve() == PRETRAINED:
        existing = [f for f in REPORT_FILES if (out / f).exists()]
        if existing and not args.overwrite:
            raise ValueError(f"{str(out)!r} already holds a report ({', '.join(existing)}); "
                             "pass --overwrite to replace it")
        return out
    return prepare_output_dir(out, overwrite=args.overwrite)


if __name__ == "__main__":
    sys.exit(main())

"""``bridgewalk gait optimize|tune``: optimise a footstep (eq. 12) or tune its baseline's
gains, both by differential evolution."""

from __future__ import annotations

import argparse
import json
from contextlib import contextmanager
from pathlib import Path

from bridgewalk_env.distributed import add_ray_option


def _de_arguments(p: argparse.ArgumentParser, maxiter: int, popsize: int, seed: int, workers: int, per: str) -> None:
    """The arguments both differential-evolution actions share (their defaults differ)."""
    p.add_argument("--gait", choices=("normal", "legs-together"), required=True)
    p.add_argument("--maxiter", type=int, default=maxiter, help=f"DE generations (default {maxiter})")
    p.add_argument("--popsize", type=int, default=popsize, help=f"DE population per {per} (default {popsize})")
    p.add_argument("--seed", type=int, default=seed, help=f"DE seed (default {seed})")
    p.add_argument("--workers", type=int, default=workers,
                   help=f"processes (-1: all cores; default {workers}); with --ray those of the Ray pool "
                        "(-1: one per CPU of the cluster)")
    add_ray_option(p, "evaluate the population on Ray's multiprocessing Pool")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out file")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    p = sub.add_parser("optimize", help="optimise the supporting points of a gait (DE, eq. 12)")
    _de_arguments(p, maxiter=80, popsize=8, seed=1, workers=-1, per="parameter")
    p.add_argument("--joint-range", type=float, default=6.0,
                   help="half-width of the search box around each supporting point, deg (default 6)")
    p.add_argument("--recombination", type=float, default=0.8,
                   help="DE crossover probability in (0, 1] (default 0.8; a low value moves few supporting "
                        "points per trial; on the walker-load branch 0.1 did not improve a good start either)")
    p.add_argument("--polish", type=int, default=0, metavar="N",
                   help="after DE, polish the best plan by bounded Powell for at most N evaluations of J "
                        "(serial, ~35 ms each for the normal gait; default 0: none). DE does not polish a good "
                        "start; with --maxiter 0 only the polish runs")
    first = p.add_mutually_exclusive_group()
    first.add_argument("--continue", dest="resume", action="store_true",
                       help="start from the shipped gait file (box centred on it) instead of the template")
    first.add_argument("--start", metavar="JSON",
                       help="start from this gait file (a previous round's --out; box centred on it)")
    p.add_argument("--weight", action="append", default=[], metavar="KEY=VALUE",
                   help="a footstep-cost weight other than its default (CostWeights; repeatable)")
    p.add_argument("--out", metavar="JSON", help="write the gait file here (default: print the record only)")
    p.set_defaults(_run=_optimize)
    t = sub.add_parser("tune", help="tune the baseline's gains on rigid ground (DE, sim/tune.py)")
    _de_arguments(t, maxiter=12, popsize=6, seed=0, workers=1, per="gain")
    t.add_argument("--steps", type=int, default=20, help="footsteps per start (default 20)")
    t.add_argument("--starts", type=int, default=6, help="perturbed starts besides the nominal one (default 6)")
    t.add_argument("--graded", action="store_true",
                   help="smooth factors in the robustness score (exp(-3 d), never 0; sim/tune.py)")
    t.add_argument("--load", action="store_true",
                   help="score the nominal walk's load against a person's too (sim/tune.py load_factor; "
                        "needs --steps >= 8)")
    t.add_argument("--out", metavar="JSON", required=True, help="write the tuned gains and the record here")
    t.set_defaults(_run=_tune)


def run(args: argparse.Namespace) -> int:
    if args.out and Path(args.out).exists() and not args.overwrite:
        raise ValueError(f"{args.out} exists; pass --overwrite to replace it")
    if args.workers == 0 or args.workers < -1:
        raise ValueError(f"--workers must be -1 (all cores) or >= 1, got {args.workers}")
    return args._run(args)


@contextmanager
def _de_workers(args: argparse.Namespace):
    """The ``workers`` of differential evolution: ``--workers`` here, or with ``--ray`` the
    ``map`` of a Ray pool of ``--workers`` processes (-1: one per CPU of the cluster). Either
    way DE updates its population once per generation (``updating='deferred'``), so the same
    seed gives the same result on both (tested)."""
    if args.ray is None:
        yield args.workers
        return
    from bridgewalk_env.distributed import ray_pool, ray_session

    with ray_session(args.ray), ray_pool(None if args.workers == -1 else args.workers) as pool:
        yield pool.map


def _optimize(args: argparse.Namespace) -> int:
    from bridgewalk_env.gait.library import load_gait, save_gait
    from bridgewalk_env.gait.optimize import DESettings, optimize_gait

    settings = DESettings(maxiter=args.maxiter, popsize=args.popsize, seed=args.seed, joint_range_deg=args.joint_range,
                          recombination=args.recombination, polish=args.polish)
    weights = _cost_weights(args.weight)
    start = previous = None
    if args.resume or args.start:
        start = load_gait(Path(args.start) if args.start else args.gait)
        if start.name != args.gait:
            raise ValueError(f"--start {args.start} is a {start.name!r} gait, not --gait {args.gait!r}")
        previous = start.meta.get("optimisation", {})
    with _de_workers(args) as workers:
        plan, record = optimize_gait(args.gait, settings=settings, weights=weights, workers=workers, start=start,
                                     previous=previous)
    if args.out:
        save_gait(plan, record, args.out)
    print(json.dumps({k: record[k] for k in ("J_initial", "J_start", "J_optimised", "evaluations", "wall_time_s")
                      if k in record}, indent=2))
    return 0


def _cost_weights(pairs: list[str]):
    """CostWeights with ``key=value`` overrides; unknown keys and bad values name the choices."""
    from dataclasses import fields

    from bridgewalk_env.gait.inverse_dynamics import CostWeights

    kinds = {f.name: f.type for f in fields(CostWeights)}
    over = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or key not in kinds:
            raise ValueError(f"--weight must be KEY=VALUE with KEY one of {', '.join(kinds)}, got {pair!r}")
        try:
            over[key] = int(value) if kinds[key] in (int, "int") else float(value)
        except ValueError:
            raise ValueError(f"--weight {key} must be a number, got {value!r}") from None
        if over[key] < 0:
            raise ValueError(f"--weight {key} must be >= 0, got {value}")
    return CostWeights(**over)


def _tune(args: argparse.Namespace) -> int:
    """Start from the shipped gains; write them, the score and the settings to --out (JSON).
    The gains go into ``configs/control/baseline.yaml`` by hand, with a comment."""
    import time
    from dataclasses import asdict

    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.sim.tune import GAIN_NAMES, robustness, tune_baseline, vector_from_gains
    from bridgewalk_env.io import write_json
    from bridgewalk_env.sim.simulator import WalkSimulator

    for name, low in (("maxiter", 1), ("popsize", 2), ("steps", 8 if args.load else 1), ("starts", 0)):
        if getattr(args, name) < low:
            raise ValueError(f"--{name} must be >= {low}{' with --load' if args.load and name == 'steps' else ''}, "
                             f"got {getattr(args, name)}")
    shipped = load_baseline_gains(args.gait)
    seeds = (None, *range(args.starts))
    x0 = vector_from_gains(shipped)
    with _de_workers(args) as workers:  # Ray (if asked) is connected before the first walk
        before = robustness(WalkSimulator(args.gait, gains=shipped), seeds, args.steps, args.graded, args.load)
        t0 = time.perf_counter()

        def progress(intermediate_result):
            print(f"  generation: best robustness {-intermediate_result.fun:.4f}, {time.perf_counter() - t0:.0f} s",
                  flush=True)

        gains, score, info = tune_baseline(args.gait, shipped, x0=x0, seeds=seeds, n_steps=args.steps,
                                           maxiter=args.maxiter, popsize=args.popsize, seed=args.seed,
                                           workers=workers, callback=progress, graded=args.graded, load=args.load)
    record = {"gait": args.gait, "robustness_before": before, "robustness": score,
              "gains": dict(zip(GAIN_NAMES, info["x"])), "gains_full": asdict(gains),
              "settings": {k: getattr(args, k) for k in ("maxiter", "popsize", "seed", "steps", "starts", "graded",
                                                          "load")},
              "nfev": info["nfev"], "wall_time_s": time.perf_counter() - t0}
    write_json(args.out, record)
    print(json.dumps({k: record[k] for k in ("robustness_before", "robustness", "gains", "wall_time_s")}, indent=2))
    return 0

"""Where ``evaluate.py``'s time goes, and the old way against the new one in the same run.

    python benchmarks/bench_evaluate.py [--n-episodes 2] [--n-grid 3] [--no-floquet]

Both controllers of the default evaluation (the baseline and the shipped policy) on the
same settings, after one tiny warm-up that loads the compiled kernels:

- **old**: as ``evaluate.py`` ran before issue 18: one process, controllers one after the
  other, torch with its default thread count; timed per phase (margin search, Floquet) and
  the share of the policy's ``predict`` calls;
- **new**: :func:`agents.protocol.run_jobs` with ``--workers`` processes (default 2) and
  one torch thread each (``evaluate.py``'s defaults now).

Prints wall and CPU seconds of each and their ratio, and checks that both give the same
results (every number of every controller's result). On a machine shared with other
jobs the wall times depend on the load: compare the figures of one run.
"""

from __future__ import annotations

import argparse
import json
import resource
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "pretrained" / "ppo_s0" / "best_model.zip"  # seed 0: the default run's policy
PROTOCOL_KEYS = ("critical_compliance_ci95", "critical_f1", "critical_f1_ci95", "ci_method", "n_seeds", "censored",
                 "seeds")


def cpu_seconds() -> float:
    """User + system CPU of this process and its finished children."""
    s, c = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


class Timed:
    """A controller whose ``predict`` calls are timed."""

    def __init__(self, controller):
        self.controller, self.seconds, self.calls = controller, 0.0, 0

    def predict(self, *args, **kwargs):
        t = time.perf_counter()
        out = self.controller.predict(*args, **kwargs)
        self.seconds += time.perf_counter() - t
        self.calls += 1
        return out


def old_way(settings, with_floquet: bool) -> tuple[dict, dict]:
    from agents.baseline import BaselinePolicy
    from agents.evaluation import stability_margin
    from agents.loading import load_controller
    from agents.protocol import floquet

    results, phases = {}, {}
    for name, controller in (("baseline", BaselinePolicy()), ("learned", load_controller(MODEL))):
        timed = Timed(controller)
        t0 = time.perf_counter()
        res = stability_margin(timed, settings)
        t1 = time.perf_counter()
        res["floquet"] = floquet(controller, {}) if with_floquet else None
        t2 = time.perf_counter()
        results[name] = res
        phases[name] = {"margin_s": t1 - t0, "predict_s": timed.seconds, "predict_calls": timed.calls,
                        "floquet_s": t2 - t1}
    return results, phases


def new_way(settings, with_floquet: bool, workers: int) -> dict:
    from agents.protocol import Job, run_jobs

    jobs = [Job("baseline", "baseline"), Job("learned", "model", str(MODEL))]
    results = run_jobs(jobs, settings, {}, with_floquet=with_floquet, workers=workers, threads=1)
    return {job.name: {k: v for k, v in res.items() if k not in PROTOCOL_KEYS} for job, res in zip(jobs, results)}


def comparable(results: dict) -> dict:
    """The results without the Floquet computation's own wall time."""
    out = json.loads(json.dumps(results))
    for res in out.values():
        if res.get("floquet"):
            res["floquet"].pop("time_s", None)
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n-episodes", type=int, default=2)
    p.add_argument("--n-grid", type=int, default=3)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--no-floquet", action="store_true")
    args = p.parse_args()
    import torch

    from agents.evaluation import MarginSettings, run_episodes
    from agents.baseline import BaselinePolicy

    default_threads = torch.get_num_threads()
    settings = MarginSettings(n_episodes=args.n_episodes, n_grid=args.n_grid)
    t = time.perf_counter()
    run_episodes(BaselinePolicy(), [1.0], 1, max_episode_steps=5)  # load / compile the kernels
    print(f"warm-up (kernels loaded or compiled): {time.perf_counter() - t:.1f} s wall")

    c0, t0 = cpu_seconds(), time.perf_counter()
    old, phases = old_way(settings, not args.no_floquet)
    old_wall, old_cpu = time.perf_counter() - t0, cpu_seconds() - c0
    c0, t0 = cpu_seconds(), time.perf_counter()
    new = new_way(settings, not args.no_floquet, args.workers)
    new_wall, new_cpu = time.perf_counter() - t0, cpu_seconds() - c0

    print(f"settings: {args.n_episodes} episodes x {args.n_grid}-point grid, Floquet {not args.no_floquet}")
    print(f"old: one process, torch threads {default_threads}")
    for name, ph in phases.items():
        print(f"  {name:8s} margin search {ph['margin_s']:7.1f} s (of which predict {ph['predict_s']:6.1f} s in "
              f"{ph['predict_calls']} calls), Floquet {ph['floquet_s']:6.1f} s")
    print(f"  total {old_wall:7.1f} s wall, {old_cpu:7.1f} s CPU")
    print(f"new: {args.workers} processes, torch threads 1")
    print(f"  total {new_wall:7.1f} s wall, {new_cpu:7.1f} s CPU (workers' start-up included)")
    print(f"ratio old / new: {old_wall / new_wall:.2f} wall, {old_cpu / new_cpu:.2f} CPU")
    same = json.dumps(comparable(old), sort_keys=True) == json.dumps(comparable(new), sort_keys=True)
    print(f"results identical: {same}")
    if not same:
        raise SystemExit("the new way changed the results")


if __name__ == "__main__":
    main()

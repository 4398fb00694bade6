"""The normal baseline's tune (graded, load factor) with some gain bounds replaced: e.g. a
compliant knee (people's knee quasi-stiffness in weight acceptance ≈ 180-450 N m/rad;
Shamaei et al. 2013, Pfeifer et al. 2014), the start clipped into the box.
PYTHONPATH=$PWD python tools/walker_load/tune_bounded.py OUT.json SEED kp_knee=150:500 kd_knee=2:40 ...
Environment: GAIT (normal), LOAD_SKIP (deficits left out of the load factor), MAXITER (12), WORKERS (-1: all
cores), FF_DS (the feed-forward's double-support split, pads | load; default: the config's), PLAN (a gait
file to tune for; default the shipped plan of GAIT)."""
import sys, json, time
from dataclasses import asdict
import numpy as np
import os
GAIT = os.environ.get("GAIT", "normal")
import bridgewalk_env.sim.tune as T
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.sim.simulator import WalkSimulator



SKIP = [k for k in os.environ.get("LOAD_SKIP", "").split(",") if k]  # deficits the gains cannot move (e.g. coverage_knee: the plan's)


def _load_factor_without(sim, trajectory, graded=False):
    """T.load_factor without the deficits named in LOAD_SKIP (so the rest keep a slope)."""
    from bridgewalk_env.gait.load import gait_load, person_deficits
    from bridgewalk_env.gait.normative import load_normative
    try:
        rep = gait_load(trajectory["t"], trajectory["q"], trajectory["grf"], sim.body.weight,
                        normative=load_normative(), strikes_per_footstep=sim.strikes_per_footstep)
    except ValueError:
        return 0.0
    d = float(sum(v for k, v in person_deficits(rep).items() if not any(k.startswith(s) for s in SKIP)))
    return float(np.exp(-3.0 * d)) if graded else max(0.0, 1.0 - d)


def main():
    if SKIP:
        T.load_factor = _load_factor_without
    out, seed = sys.argv[1], int(sys.argv[2])
    bounds = list(T.GAIN_BOUNDS)
    for kv in sys.argv[3:]:
        k, v = kv.split("="); lo, hi = map(float, v.split(":")); bounds[T.GAIN_NAMES.index(k)] = (lo, hi)
    T.GAIN_BOUNDS = tuple(bounds)
    shipped = load_baseline_gains(GAIT)
    if os.environ.get("FF_DS"):  # the feed-forward's double-support split (pads | load)
        from dataclasses import replace
        shipped = replace(shipped, feedforward_double_support=os.environ["FF_DS"])
    x0 = np.clip(T.vector_from_gains(shipped), [b[0] for b in bounds], [b[1] for b in bounds])
    seeds = (None, 0, 1, 2, 3) if GAIT == "normal" else (None, 0, 1, 2)  # as tune.sh / tune_lt.sh
    load = GAIT == "normal"  # the load factor's bands are normal walking's
    t0 = time.perf_counter()
    walked = GAIT
    if os.environ.get("PLAN"):  # a gait file to tune for instead of the shipped plan
        from bridgewalk_env.gait.library import load_gait
        walked = load_gait(os.environ["PLAN"])
    before = T.robustness(WalkSimulator(walked, gains=T.gains_from_vector(x0, shipped)), seeds, 16, True, load)
    print("start (clipped)", before, flush=True)
    gains, score, info = T.tune_baseline(walked, shipped, x0=x0, seeds=seeds, n_steps=16, maxiter=int(os.environ.get("MAXITER", "12")), popsize=6, seed=seed,
                                         workers=int(os.environ.get("WORKERS", "-1")), graded=True, load=load,
                                         callback=lambda x, convergence: print("  generation %.0f s" % (time.perf_counter() - t0), flush=True))
    rec = {"gait": GAIT, "plan": os.environ.get("PLAN"), "robustness_before": before, "robustness": score, "gains": dict(zip(T.GAIN_NAMES, info["x"])),
           "gains_full": asdict(gains), "bounds": bounds, "load_skip": SKIP, "wall_time_s": time.perf_counter() - t0}
    json.dump(rec, open(out, "w"), indent=2)
    print(json.dumps({k: rec[k] for k in ("robustness_before", "robustness", "gains")}, indent=2))


if __name__ == "__main__":
    main()

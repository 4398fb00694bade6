"""Reference outputs for refactoring: run them before and after a change that must not
alter any number, and compare the two files (``--compare A B``).

Records (sha256 of every float64 array, plus the scalars themselves):
gait J of both shipped plans (default and recorded weights); a 30-footstep closed-loop
walk of each gait on rigid ground and on the default bridge (full trajectory); the
baseline crossing of compliance 4 with its report; a fig13 search (coarse grid, both
gaits); 300 env steps from seed 0 with seeded random actions; the shipped policy's and
the baseline's evaluation episodes at three compliances; both stride-map Floquet
measures; Hof's margins and heel strikes of a walk.

    python tools/reference_outputs.py OUT.json
    python tools/reference_outputs.py --compare BEFORE.json AFTER.json
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path
import time

import numpy as np


def _h(a) -> str:
    a = np.ascontiguousarray(np.asarray(a, dtype=np.float64))
    return hashlib.sha256(a.tobytes() + str(a.shape).encode()).hexdigest()[:20]


def _plain(x):
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return {"sha": _h(x), "shape": list(x.shape)} if x.dtype.kind == "f" or x.size > 8 else x.tolist()
    if isinstance(x, (np.floating,)):
        return float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, float):
        return repr(x)
    return x


def record() -> dict:
    from bridgewalk_env.bridge import Bridge
    from bridgewalk_env.human import HumanBody
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.gait.inverse_dynamics import CostWeights, footstep_cost
    from bridgewalk_env.sim.simulator import WalkSimulator
    from bridgewalk_env.analysis.hof import margins_at_heel_strikes
    from bridgewalk_env.bridge.compliance import make_bridge
    from bridgewalk_env.dynamics.events import detect_heel_strikes
    from bridgewalk_env.experiments.common import crossing_report, load_experiment_config
    from bridgewalk_env.experiments.fig13 import search_gait
    from bridgewalk_env.experiments.floquet import baseline_floquet
    from bridgewalk_env.sim.crossing import make_simulator, run_crossing

    out: dict = {}
    body = HumanBody.default()
    for g in ("normal", "legs-together"):
        plan = load_gait(g)
        w = CostWeights(**plan.meta["optimisation"]["weights"])
        out[f"J/{g}/default"] = repr(float(footstep_cost(plan, body)))
        out[f"J/{g}/recorded"] = repr(float(footstep_cost(plan, body, w)))
        for ground in ("rigid", "bridge"):
            sim = WalkSimulator(g, bridge=None if ground == "rigid" else Bridge.default())
            s = sim.run(30, record=True)
            out[f"walk/{g}/{ground}"] = _plain(s)
            if ground == "rigid":
                tr = s["trajectory"]
                m = margins_at_heel_strikes(sim.body, tr["t"], tr["q"], tr["qd"], tr["grf"])
                out[f"hof/{g}"] = _plain(m.summary()) | {"margin": _h(m.margin)}
                out[f"strikes/{g}"] = _plain(detect_heel_strikes(tr["t"], tr["grf"], sim.body.weight))
    cfg = load_experiment_config()
    sim = make_simulator("normal", make_bridge(4.0), cfg.crossing)
    cr = run_crossing(sim, cfg.crossing)
    out["crossing/normal/c4"] = _plain(crossing_report(cr, cfg.crossing))
    out["crossing/normal/c4/arrays"] = [_h(a) for a in (cr.t, cr.q, cr.grf, cr.deck_y, cr.eta, cr.x_cop, cr.a_mid,
                                                         cr.a_under, cr.a_mid_band, cr.a_under_band, cr.uy_mid)]
    cfg13 = load_experiment_config({"fig13": {"n_grid": 5, "rel_tol": 0.3}})
    for g in ("normal", "legs-together"):
        res, pred = search_gait(g, cfg13)
        out[f"fig13/{g}"] = _plain(res.to_dict()) | {"runs": _plain(pred.runs)}
    # env
    import gymnasium as gym
    import bridgewalk_env  # noqa: F401

    env = gym.make("BridgeWalk-v0")
    obs, info = env.reset(seed=0)
    env.action_space.seed(0)
    rows = [obs]
    rew, infos = [], []
    for _ in range(300):
        obs, r, term, trunc, info = env.step(env.action_space.sample())
        rows.append(obs)
        rew.append(r)
        infos.append(_plain(info))
        if term or trunc:
            obs, info = env.reset()
            rows.append(obs)
    out["env/obs"] = _h(np.array(rows))
    out["env/rew"] = _h(np.array(rew))
    out["env/info"] = hashlib.sha256(json.dumps(infos, sort_keys=True).encode()).hexdigest()[:20]
    # evaluation
    from agents.baseline import BaselinePolicy
    from agents.evaluation import run_episodes
    from agents.loading import load_controller
    from agents.stepmap import controller_floquet

    learned = load_controller("pretrained/ppo_s0/best_model.zip")
    for name, ctl in (("learned", learned), ("baseline", BaselinePolicy())):
        res = run_episodes(ctl, [1.0, 100.0, 500.0], 4)
        out[f"eval/{name}"] = [_plain(r.to_dict()) for r in res]
    out["floquet/controller"] = _plain({k: v for k, v in controller_floquet(n_strides=2, check=False).items()
                                        if k != "time_s"})
    fq = baseline_floquet("normal", max_iter=6, check=False)
    out["floquet/baseline"] = _plain(fq.to_dict()) | {"J": _h(fq.jacobian)}
    return out


def compare(a: str, b: str) -> int:
    A, B = json.load(open(a)), json.load(open(b))
    bad = [k for k in sorted(set(A) | set(B)) if k != "_meta" and A.get(k) != B.get(k)]
    for k in bad:
        print("DIFFERS:", k)
    print(f"{len(A) - 1} entries, {len(bad)} differ")
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(description="reference outputs for a change that must not alter any number")
    p.add_argument("out", nargs="?", help="write the record here (a .json file that does not exist yet)")
    p.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"), help="compare two records")
    args = p.parse_args(argv)
    if args.compare:
        return compare(*args.compare)
    if not args.out or not args.out.endswith(".json"):
        p.error(f"OUT must be a .json path, got {args.out!r}")
    if Path(args.out).exists():
        p.error(f"{args.out} exists; remove it first")
    t0 = time.time()
    res = record()
    res["_meta"] = {"wall_s": time.time() - t0}
    tmp = Path(args.out + ".part")
    tmp.write_text(json.dumps(res, indent=1, sort_keys=True))
    tmp.replace(args.out)  # nothing half-written under OUT
    print(f"{len(res) - 1} entries in {time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

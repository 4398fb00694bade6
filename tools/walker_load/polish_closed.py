"""Polish a gait plan on J plus its closed loop's force shape (issue 15's first-hump bump).

The plan's cost J judges the plan under inverse dynamics; the closed loop (baseline gains,
feed-forward without the double-support squeeze) turns the plan's first-hump shoulder into a
second bump. Here each candidate plan is also walked by the baseline (FOOTSTEPS, rigid
ground, nominal start) and J gets

    (W_SHAPE * force_deviation)^2 + W_MAXIMA * extra_maxima + W_DLF * dlf_excess + FALL (if it falls)

of the closed loop after its first 4 footsteps (``plan_load_measures`` against Gutenberg's
mean per-foot force, as the plan's own ``grf_shape`` term), the candidate's landings (its
phase-reset touchdowns) found anew each time. Powell in the bounded box around the start
(``JR`` degrees, default 3), as polish.py.

PYTHONPATH=$PWD python tools/walker_load/polish_closed.py START.json OUT.json MAXFEV [GAINS.json] [KEY=VALUE ...]
(GAINS.json: a tune record whose gains_full are walked, default the shipped normal gains; the
feed-forward is always the squeeze-free one; KEY=VALUE: CostWeights overrides.)
Environment: W_SHAPE (15), W_MAXIMA (0.5), W_DLF (0; on Σ max(0, DLF2..4 − 0.1)), FALL (100), JR (3),
FOOTSTEPS (12 walked, the first 4 not judged), W_AP (0): (W_AP * ap_deviation)^2, the closed
loop's horizontal force against people's (Fukuchi 2018, as the plan's ``grf_ap``), W_ANGLES (0) and ANGLE_K (1.5): the term
(W_ANGLES * e)^2 with e the RMS over the closed loop's mean stride (Fukuchi's percentages)
and the three joints of max(0, |ψ − mean| / SD − ANGLE_K) — the walked angles, not the plan's
(``angles`` in J judges the plan against ± 1 SD); ANGLE_JOINTS (hip,knee,ankle) limits it.
WALKED_PACE (0): 1 judges the closed loop's footsteps and harmonics at its walked footstep time
(60 / cadence from its heel strikes) instead of the plan's: a candidate that walks a few per
cent off its plan's pace has its DLFs fitted at the wrong frequency otherwise (a 2.0-Hz family
anchor walking 2.08 Hz read DLF2 < 0.10 here and 0.134 in ``gait_load``). The rounds so far ran
with 0.
"""
import json
import os
import sys
import time
from dataclasses import asdict, replace

import numpy as np
from scipy.optimize import minimize

from bridgewalk_env.control.baseline import load_baseline_gains, load_tuned_gains
from bridgewalk_env.gait.inverse_dynamics import CostWeights, footstep_cost, plan_landings
from bridgewalk_env.gait.library import load_gait, save_gait
from bridgewalk_env.gait.load import band_coverage, plan_load_measures, stride_angles, strides
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.gait.optimize import DESettings, _Objective, parameter_bounds
from bridgewalk_env.human import HumanBody
from bridgewalk_env.sim.simulator import WalkSimulator

W_SHAPE = float(os.environ.get("W_SHAPE", "15"))
W_MAXIMA = float(os.environ.get("W_MAXIMA", "0.5"))
FALL = float(os.environ.get("FALL", "100"))
W_DLF = float(os.environ.get("W_DLF", "0"))
FOOTSTEPS, SKIP = int(os.environ.get("FOOTSTEPS", "12")), 4
W_ANGLES = float(os.environ.get("W_ANGLES", "0"))
W_AP = float(os.environ.get("W_AP", "0"))
WALKED_PACE = os.environ.get("WALKED_PACE", "0") == "1"
ANGLE_K = float(os.environ.get("ANGLE_K", "1.5"))
JOINTS = ("hip", "knee", "ankle")
ANGLE_JOINTS = [JOINTS.index(j) for j in os.environ.get("ANGLE_JOINTS", ",".join(JOINTS)).split(",")]


def angle_excess(t, q, grf, weight, normative):
    """RMS of max(0, |ψ − mean| / SD − ANGLE_K) over the mean walked stride and ANGLE_JOINTS;
    also the coverage of mean ± 2 SD per joint."""
    ang = np.degrees(stride_angles(t, q[:, 3:], strides(t, grf, weight), normative.cycle_percent)).mean(axis=0)
    z = np.abs(ang - normative.angle_mean) / normative.angle_sd
    e = float(np.sqrt(np.mean(np.maximum(0.0, z[:, ANGLE_JOINTS] - ANGLE_K) ** 2)))
    return e, {f"coverage_{n}": band_coverage(ang[:, j], normative.angle_mean[:, j], normative.angle_sd[:, j])
               for j, n in enumerate(JOINTS)}


def closed_loop(plan, body, gains, normative):
    """(term, measures) of the closed loop of ``plan``."""
    try:
        sim = WalkSimulator(plan, body=body, gains=gains)
        sim.reset()
        out = sim.run(FOOTSTEPS, record=True)
    except (FloatingPointError, ValueError):
        return FALL, {"failed": 1.0}
    if out["steps_completed"] < FOOTSTEPS:
        return FALL, {"steps": float(out["steps_completed"])}
    tr = out["trajectory"]
    step_time = 60.0 / out["cadence"] if WALKED_PACE else plan.step_time
    k0 = int(round(SKIP * step_time / sim.ctrl_dt))
    n = int(round((FOOTSTEPS - SKIP - 1) * step_time / sim.ctrl_dt))
    t, q, g = tr["t"][k0:k0 + n + 1], tr["q"][k0:k0 + n + 1], tr["grf"][k0:k0 + n]  # per foot (n, 2, 2)
    m = plan_load_measures(t - t[0], q, g, body.weight, step_time, FOOTSTEPS - SKIP - 1,
                           reference=(normative.stance_percent, normative.force_mean),
                           reference_ap=(normative.fx_stance_percent, normative.fx_mean))
    term = (W_SHAPE * m["force_deviation"]) ** 2 + W_MAXIMA * m["extra_maxima"] + W_DLF * m["dlf_excess"]
    term += (W_AP * m["ap_deviation"]) ** 2 if W_AP > 0 else 0.0
    if W_ANGLES > 0:
        e, cov = angle_excess(tr["t"][k0:], tr["q"][k0:], tr["grf"][k0:], body.weight, normative)
        term += (W_ANGLES * e) ** 2
        m = {**m, "angle_excess": e, **cov}
    return term, m


def main():
    start, out, maxfev = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rest = sys.argv[4:]
    body = HumanBody.default()
    gains = load_baseline_gains("normal")
    if rest and rest[0].endswith(".json"):
        gains = load_tuned_gains(rest.pop(0))
    gains = replace(gains, feedforward_double_support="load")
    plan0 = load_gait(start)
    rec = json.load(open(start))["optimisation"]
    w = dict(rec["weights"])
    for kv in rest:
        k, v = kv.split("=")
        w[k] = type(getattr(CostWeights(), k))(float(v))
    weights = CostWeights(**w)
    normative = load_normative()
    obj = _Objective(plan0, body, weights)
    bounds = parameter_bounds(plan0, DESettings(joint_range_deg=float(os.environ.get("JR", "3"))))
    x0 = plan0.parameters
    t0 = time.perf_counter()
    best = {"J": np.inf, "n": 0}

    def f(x):
        j = obj(x)
        plan = plan0.with_parameters(x)
        c, m = closed_loop(replace(plan, touchdowns=plan_landings(plan, body)), body, gains, normative)
        total = j + c
        best["n"] += 1
        if total < best["J"]:
            best.update(J=total, x=np.array(x), parts=(j, c, m))
        if best["n"] % 50 == 0:
            j_, c_, m_ = best["parts"]
            print(f"{best['n']} best {best['J']:.4f} (J {j_:.4f} + closed {c_:.4f}: deviation "
                  f"{m_.get('force_deviation', float('nan')):.4f}, extra maxima {m_.get('extra_maxima', float('nan')):.0f})"
                  f" {time.perf_counter() - t0:.0f} s", flush=True)
        return total

    f0 = f(x0)
    print(f"start {f0:.4f} = J {best['parts'][0]:.4f} + closed {best['parts'][1]:.4f} {best['parts'][2]}", flush=True)
    res = minimize(f, x0, method="Powell", bounds=bounds, options={"maxfev": maxfev, "xtol": 1e-4, "ftol": 1e-5})
    plan = plan0.with_parameters(best["x"])
    plan = replace(plan, touchdowns=plan_landings(plan, body))
    j1, terms = footstep_cost(plan, body, weights, details=True)
    c1, m1 = closed_loop(plan, body, gains, normative)
    print(f"start {f0:.4f} -> {j1 + c1:.4f} (J {j1:.4f} + closed {c1:.4f}), {res.nfev} evaluations, "
          f"{time.perf_counter() - t0:.0f} s; closed loop {m1}")
    record = dict(rec)
    record.update({"J_start": float(obj(x0)), "J_optimised": float(j1),
                   "terms_optimised": {k: float(v) for k, v in terms.items()}, "weights": asdict(weights),
                   "polish": {"method": "Powell", "evaluations": int(res.nfev), "start": start,
                              "closed_loop": {"W_SHAPE": W_SHAPE, "W_MAXIMA": W_MAXIMA, "W_DLF": W_DLF, "FALL": FALL,
                                              "W_ANGLES": W_ANGLES, "ANGLE_K": ANGLE_K, "W_AP": W_AP,
                                              "WALKED_PACE": WALKED_PACE,
                                              "ANGLE_JOINTS": [JOINTS[j] for j in ANGLE_JOINTS],
                                              "footsteps": FOOTSTEPS, "skip": SKIP,
                                              "gains": asdict(gains),
                                              "feedforward_double_support": "load",
                                              "term_start": float(f0 - obj(x0)), "term": float(c1),
                                              "measures": {k: float(v) for k, v in m1.items()}}}})
    save_gait(plan, record, out)


if __name__ == "__main__":
    main()

"""Local polish of a gait plan on J (Powell, bounded box around the start).

PYTHONPATH=$PWD python tools/walker_load/polish.py START.json OUT.json MAXFEV KEY=VALUE...
(KEY=VALUE: CostWeights overrides on top of the start's recorded weights)."""
import sys, json, time, numpy as np
from dataclasses import replace, asdict
from scipy.optimize import minimize
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import CostWeights, footstep_cost, plan_landings
from bridgewalk_env.gait.optimize import _Objective, parameter_bounds, DESettings

start, out, maxfev = sys.argv[1], sys.argv[2], int(sys.argv[3])
body = HumanBody.default()
plan0 = load_gait(start)
rec = json.load(open(start))["optimisation"]
w = dict(rec["weights"])
for kv in sys.argv[4:]:
    k, v = kv.split("="); w[k] = type(getattr(CostWeights(), k))(float(v))
weights = CostWeights(**w)
obj = _Objective(plan0, body, weights)
x0 = plan0.parameters
bounds = parameter_bounds(plan0, DESettings(joint_range_deg=float(os_jr) if (os_jr := __import__("os").environ.get("JR")) else 3.0))
t0 = time.perf_counter(); j0 = obj(x0); print("J start %.4f (%.3f s)" % (j0, time.perf_counter() - t0), flush=True)
best = {"J": j0, "n": 0}
def f(x):
    j = obj(x); best["n"] += 1
    if j < best["J"]:
        best["J"] = j; best["x"] = np.array(x)
    if best["n"] % 200 == 0:
        print(best["n"], "best J %.4f" % best["J"], "%.0f s" % (time.perf_counter() - t0), flush=True)
    return j
res = minimize(f, x0, method="Powell", bounds=bounds, options={"maxfev": maxfev, "xtol": 1e-4, "ftol": 1e-5})
print("Powell fun %.4f, best seen %.4f" % (res.fun, best["J"]))
plan = plan0.with_parameters(best.get("x", x0))
plan = replace(plan, touchdowns=plan_landings(plan, body))
j1, terms = footstep_cost(plan, body, weights, details=True)
print("J %.4f -> %.4f, %d evaluations, %.0f s" % (j0, j1, res.nfev, time.perf_counter() - t0))
print({k: round(float(v), 4) for k, v in terms.items()})
from bridgewalk_env.gait.library import save_gait
record = dict(rec); record.update({"J_start": float(j0), "J_optimised": float(j1), "terms_optimised": {k: float(v) for k, v in terms.items()},
               "weights": asdict(weights), "polish": {"method": "Powell", "evaluations": int(res.nfev), "start": start}})
save_gait(plan, record, out)

"""Least-squares polish of a gait file: python lsq.py IN.json OUT.json MAXFEV [key=weight ...]"""
import sys, json, time, numpy as np
from dataclasses import replace, asdict
from scipy.optimize import least_squares
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait, save_gait, foot_model
from bridgewalk_env.gait.inverse_dynamics import footstep_cost, CostWeights, plan_landings, FAIL_COST
body = HumanBody.default()
src, dst, maxfev = sys.argv[1], sys.argv[2], int(sys.argv[3])
plan = load_gait(src)
rec = plan.meta["optimisation"]
w = dict(rec["weights"]); w.update({k: float(v) for k, v in (a.split("=") for a in sys.argv[4:])}); w["footsteps"] = int(w["footsteps"])
W = CostWeights(**w)
x0 = plan.parameters
scale = np.r_[np.full(plan.points.size, np.radians(1.0)), [0.005, 0.01, 0.03, 0.03, 0.05]]
NAMES = None
def res(z):
    global NAMES
    J, t = footstep_cost(plan.with_parameters(x0 + z * scale), body, W, details=True)
    if t.get("failed") or J >= FAIL_COST:
        return np.full(len(NAMES), 1e3 / np.sqrt(len(NAMES)))
    keys = [k for k in t if k not in ("step", "slip_m", "deepest_m", "u_rms", "failed")]
    NAMES = NAMES or keys
    return np.sqrt(np.maximum([t[k] for k in NAMES], 0.0))
tt = time.perf_counter()
r0 = res(np.zeros_like(x0))
print("J0", r0 @ r0, flush=True)
z = np.zeros_like(x0); used = 0
while used < maxfev:
    out = least_squares(res, z, method="trf", diff_step=0.02, max_nfev=maxfev - used, x_scale=1.0, xtol=1e-12, ftol=1e-5, verbose=1)
    used += out.nfev
    print("restart", used, 2 * out.cost, out.message, flush=True)
    if np.allclose(out.x, z):
        break
    z = out.x
new = plan.with_parameters(x0 + out.x * scale)
new = replace(new, touchdowns=plan_landings(new, body))
j1, terms = footstep_cost(new, body, W, details=True)
print("J", r0 @ r0, "->", 2 * out.cost, "touchdowns updated:", j1, out.nfev, "evals", time.perf_counter() - tt, "s")
print({k: round(float(v), 3) for k, v in terms.items()})
rec = dict(rec, J_optimised=float(j1), weights=asdict(W), polish={"method": "least_squares trf", "nfev": int(out.nfev), "J_before": float(r0 @ r0), "scale_deg": 1.0},
           terms_optimised={k: float(v) for k, v in terms.items()}, foot_model=foot_model(body))
save_gait(new, rec, dst)

"""Re-pose the right leg's supporting points of a plan: one joint's angle given, the other two of
hip, knee and ankle solved so that the foot's loaded contact point(s) (both points in swing) stay
where the plan's inverse dynamics put them one stride in (issue 15's knee and ankle); then J of
the re-posed plan under its recorded weights.

PYTHONPATH=$PWD python tools/walker_load/repose_leg.py START.json OUT.json KNOT:JOINT=DEG ...
(KNOT: index of the supporting point, JOINT: hip | knee | ankle, DEG: the project's sign.)"""
import json, sys, numpy as np
from dataclasses import replace
from scipy.optimize import least_squares
from bridgewalk_env.gait.library import load_gait, save_gait
from bridgewalk_env.gait.inverse_dynamics import plan_landings, footstep_cost, CostWeights, simulate_plan
from bridgewalk_env.human import HumanBody
src, out = sys.argv[1], sys.argv[2]
JOINTS = ("hip", "knee", "ankle")
targets = []
for a in sys.argv[3:]:
    knot, rest = a.split(":")
    joint, deg = rest.split("=")
    targets.append((int(knot), JOINTS.index(joint), float(deg)))
p = load_gait(src); rec = json.load(open(src))["optimisation"]
body = HumanBody.default()
sim = simulate_plan(p, body, n_steps=4.0)
pts = p.points.copy()
for i, jg, deg in targets:
    free = [j for j in range(3) if j != jg]
    t = p.period * (1.0 + p.phases[i])
    k = int(np.argmin(np.abs(sim["t"] - t)))
    q = sim["q"][k].copy()
    pos, _ = body.contact_point_states(q, np.zeros(9))
    g = sim["grf"][min(k, len(sim["grf"]) - 1)]
    loaded = [c for c in (0, 1) if g[c, 1] > 1.0]
    if not loaded:
        loaded = [0, 1]
    def res(x):
        qq = q.copy(); qq[3 + jg] = np.radians(deg); qq[3 + free[0]], qq[3 + free[1]] = x
        pp, _ = body.contact_point_states(qq, np.zeros(9))
        return (pp[loaded] - pos[loaded]).ravel()
    r = least_squares(res, [q[3 + free[0]], q[3 + free[1]]])
    new = q[3:6].copy(); new[jg] = np.radians(deg); new[free] = r.x
    print(f"knot {i} (phase {p.phases[i]:.4f}): loaded {loaded}; (hip, knee, ankle) {np.degrees(q[3:6]).round(1)} -> "
          f"{np.degrees(new).round(1)}; residual {np.abs(r.fun).max()*1000:.1f} mm; plan knot {np.degrees(pts[i]).round(1)}")
    pts[i] += new - q[3:6]
p2 = replace(p, points=pts)
p2 = replace(p2, touchdowns=plan_landings(p2, body))
w = CostWeights(**rec["weights"])
J, terms = footstep_cost(p2, body, w, details=True)
print("J", J, {k: round(float(v), 3) for k, v in terms.items() if float(v) > 0.01})
save_gait(p2, dict(rec), out)

"""Roll-over projection of a normal plan: hold the stance foot flat in the world (with a
small heel-to-toe ramp of its pitch) by correcting the right ankle's supporting points,
given the torso pitch that inverse dynamics gives the plan; repeated a few times.

    PYTHONPATH=$PWD python tools/walker_load/rollover.py START.json OUT.json [a b ramp_deg iters]

a, b: the flat window as fractions of the stance (default 0.15, 0.6); ramp: the foot pitch
goes from +ramp to -ramp over it (default 1 deg), so the centre of pressure moves heel -> toe.
"""
import sys
import numpy as np
from dataclasses import replace
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait, save_gait
from bridgewalk_env.gait.inverse_dynamics import simulate_plan, footstep_cost, CostWeights
from bridgewalk_env.gait.template import fit_supporting_points
from bridgewalk_env.dynamics.events import feet_loaded

body = HumanBody.default()
plan = load_gait(sys.argv[1])
a, b, ramp, iters = (float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])) if len(sys.argv) > 6 \
    else (0.15, 0.6, 1.0, 4)
edge = 0.08
P = plan.period
n_fine = 40 * len(plan.phases)
tau = np.arange(n_fine) / n_fine
weights = CostWeights(footsteps=4, stance=10, double_support=10, rolling=10)


def right_stance(sim):
    fy = sim["grf"][:, :, 1]
    loaded = feet_loaded(sim["grf"], body.weight)[:, 0]
    on = int(np.argmax(loaded))
    off = on + int(np.argmax(~loaded[on:]))
    return sim["t"][on], sim["t"][off]


for it in range(iters + 1):
    sim = simulate_plan(plan, body, 2)
    t_on, t_off = right_stance(sim)
    J, terms = footstep_cost(plan, body, weights, details=True)
    print(f"iter {it}: stance {t_on:.3f}-{t_off:.3f} s  J {J:.3f}  rolling {terms['rolling']:.3f}  "
          f"slip {terms['slip_m']:.3f}  ds {terms['double_support']:.3f}  st {terms['stance']:.3f}")
    if it == iters:
        break
    S = t_off - t_on
    t = tau * P  # plan times of the fine phases (first stride)
    psi = plan.evaluate(t)[0]
    phi2 = np.interp(t, sim["t"], sim["q"][:, 2])
    pitch = phi2 + psi[:, 0] + psi[:, 1] + psi[:, 2]
    u = (t - t_on) / S
    target = np.radians(ramp) * (1.0 - 2.0 * np.clip((u - a) / (b - a), 0.0, 1.0))
    w = np.clip(np.minimum((u - (a - edge)) / edge, ((b + edge) - u) / edge), 0.0, 1.0)
    w = 0.5 - 0.5 * np.cos(np.pi * w)
    right = psi[:, :3].copy()
    right[:, 2] += w * (target - pitch)
    points = fit_supporting_points(tau, right, len(plan.phases), P)
    plan = replace(plan, points=points)

rec = dict(load_gait(sys.argv[1]).meta.get("optimisation", {}))
rec["rollover"] = {"start": sys.argv[1], "a": a, "b": b, "ramp_deg": ramp, "iterations": iters, "J_rollover": J}
save_gait(plan, rec, sys.argv[2])

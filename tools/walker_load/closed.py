"""Closed-loop check of a plan: python closed.py [PLAN.json|template] [steps]"""
import sys, dataclasses, json, numpy as np
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import initial_plan, plan_landings
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.control.baseline import load_baseline_gains
body = HumanBody.default()
src = sys.argv[1] if len(sys.argv) > 1 else "template"
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 30
plan = initial_plan("normal", body) if src == "template" else load_gait(src)
if src == "template":
    plan = dataclasses.replace(plan, touchdowns=plan_landings(plan, body))
print("contact", body.config.contact, "touchdowns", plan.touchdowns)
gains = load_baseline_gains("normal")
if len(sys.argv) > 3:
    from bridgewalk_env.sim.tune import gains_from_vector
    gains = gains_from_vector(json.load(open(sys.argv[3]))["x"] if "x" in json.load(open(sys.argv[3])) else list(json.load(open(sys.argv[3]))["gains"].values()), gains)
sim = WalkSimulator(plan, body=body, gains=gains)
sim.reset()
out = sim.run(steps, record=True)
tr = out["trajectory"]
print("steps", out["steps_completed"], "fell", out.get("fall_reason"), "step_len", out["step_length_mean"], "speed", out["speed"])
try:
    r = gait_load(tr["t"], tr["q"], tr["grf"], body.weight, normative=load_normative())
    m, d = person_measures(r), person_deficits(r)
    for k in m: print(f"  {k:24s} {float(m[k]):8.3f}  deficit {d[k]:.2f}")
    print("  sum deficit", round(sum(d.values()), 2))
except ValueError as e:
    print("no load:", e)

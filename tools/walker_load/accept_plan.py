"""The normal gait's closed-loop acceptance measures (issue 15) for a gait file and gains.
PYTHONPATH=$PWD python tools/walker_load/accept_plan.py GAIT.json [GAINS.json]   (env FF_DS=pads|load)
(accept.py: the same for the shipped gait and gains.)"""
import os, sys
from dataclasses import replace
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative


def report(sim):
    """Print the nominal start's 30-footstep measures and how many of 20 perturbed starts walk 30."""
    ok = []
    for seed in [None] + list(range(20)):
        sim.reset(seed=seed, perturb=seed is not None); out = sim.run(30, record=True)
        if seed is None:
            tr = out["trajectory"]
            print("nominal", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 3), "step", round(out["step_length_mean"], 3), "cadence", round(out.get("cadence", 0), 1))
            r = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
            m, d = person_measures(r), person_deficits(r)
            for k in m: print(f"  {k:24s} {float(m[k]):8.3f}  deficit {d[k]:.2f}")
        else:
            ok.append(out["steps_completed"] >= 30)
    print("perturbed starts completing 30:", sum(ok), "/ 20")


if __name__ == "__main__":
    from bridgewalk_env.control.baseline import load_baseline_gains, load_tuned_gains
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.sim.simulator import WalkSimulator
    plan = load_gait(sys.argv[1])
    gains = load_baseline_gains("normal") if len(sys.argv) < 3 else load_tuned_gains(sys.argv[2])
    if os.environ.get("FF_DS"):
        gains = replace(gains, feedforward_double_support=os.environ["FF_DS"])
    print("gait", sys.argv[1], "gains", sys.argv[2] if len(sys.argv) > 2 else "shipped normal", "feed-forward", gains.feedforward_double_support)
    report(WalkSimulator(plan, gains=gains))

import sys, dataclasses, json, numpy as np
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.control.baseline import load_baseline_gains, JointGains
from bridgewalk_env.gait.load import gait_load, person_deficits, person_measures
from bridgewalk_env.gait.normative import load_normative
plan = load_gait(sys.argv[1]); base = load_baseline_gains("normal")
theta, kp, kd, tkp, svg = (float(v) for v in sys.argv[2:7])
g = dataclasses.replace(base, kp=JointGains(kp, kp, kp * 0.5), kd=JointGains(kd, kd, kd / 3),
                        balance=dataclasses.replace(base.balance, torso_kp=tkp, torso_kd=tkp * 0.09, swing_velocity_gain=svg))
sim = WalkSimulator(plan, gains=g); sim.gain_array[3, 5] = theta
ok = 0
for seed in [None] + list(range(10)):
    sim.reset(seed=seed, perturb=seed is not None); out = sim.run(30, record=True)
    ok += out["steps_completed"] >= 30
    if seed is None:
        tr = out["trajectory"]
        print("nominal", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 3), "step", round(out["step_length_mean"], 3))
        r = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
        m, d = person_measures(r), person_deficits(r)
        for k in m: print(f"  {k:24s} {float(m[k]):8.3f}  deficit {d[k]:.2f}")
        np.savez("/tmp/roles_traj.npz", **tr)
print("perturbed+nominal completing 30:", ok, "/ 11")

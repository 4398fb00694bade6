import sys, dataclasses, numpy as np
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.control.baseline import load_baseline_gains, JointGains, BalanceGains
from bridgewalk_env.sim.tune import robustness
plan = load_gait(sys.argv[1]); base = load_baseline_gains("normal")
for keep in (0.0, 1.0):
    for kp, tkp, svg in ((1500, 1000, 0.3), (800, 500, 0.3), (1500, 300, 0.2), (3000, 1000, 0.3), (1329, 1028, 0.29)):
        g = dataclasses.replace(base, kp=JointGains(kp, kp, kp * 0.5), kd=JointGains(60, 60, 20),
                                balance=dataclasses.replace(base.balance, torso_kp=tkp, torso_kd=tkp * 0.09, swing_velocity_gain=svg))
        sim = WalkSimulator(plan, gains=g)
        sim.gain_array[3, 5] = keep
        sim.reset(); out = sim.run(30, record=True)
        print("keepPD", keep, kp, tkp, svg, "steps", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 2), "step", out["step_length_mean"] and round(out["step_length_mean"], 3))

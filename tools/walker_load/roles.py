import sys, dataclasses, numpy as np
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.control.baseline import load_baseline_gains, JointGains, BalanceGains
plan = load_gait(sys.argv[1]); base = load_baseline_gains("normal")
for theta in (0.0, 0.2, 0.4):
    for kp, kd, tkp, svg in ((1500, 60, 1000, 0.3), (3000, 60, 1000, 0.3), (1329, 60, 1028, 0.29), (1329, 105, 1028, 0.29), (800, 40, 600, 0.2)):
        g = dataclasses.replace(base, kp=JointGains(kp, kp, kp * 0.5), kd=JointGains(kd, kd, kd / 3),
                                balance=dataclasses.replace(base.balance, torso_kp=tkp, torso_kd=tkp * 0.09, swing_velocity_gain=svg))
        sim = WalkSimulator(plan, gains=g)
        sim.gain_array[3, 5] = theta
        sim.reset(); out = sim.run(30, record=True)
        print("theta", theta, kp, kd, tkp, svg, "steps", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 2), "step", out["step_length_mean"] and round(out["step_length_mean"], 3), flush=True)

import sys, dataclasses, numpy as np
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.sim.simulator import WalkSimulator
from bridgewalk_env.control.baseline import load_baseline_gains, JointGains, BalanceGains
from bridgewalk_env.gait.inverse_dynamics import simulate_plan
from bridgewalk_env.human import HumanBody
plan = load_gait(sys.argv[1]); body = HumanBody.default()
base = load_baseline_gains("normal")
idsim = simulate_plan(plan, body, 4)
for kp, tkp, svg in ((3000, 0, 0), (3000, 1000, 0), (1500, 1000, 0.3), (base.kp.hip, base.balance.torso_kp, base.balance.swing_velocity_gain)):
    g = dataclasses.replace(base, kp=JointGains(kp, kp, kp * 0.5), kd=JointGains(60, 60, 20) if kp >= 1500 else base.kd,
                            balance=dataclasses.replace(base.balance, torso_kp=tkp, torso_kd=tkp * 0.09, swing_velocity_gain=svg))
    sim = WalkSimulator(plan, body=body, gains=g)
    sim.reset(); out = sim.run(30, record=True)
    tr = out["trajectory"]
    print(kp, tkp, svg, "steps", out["steps_completed"], out.get("fall_reason"), "pitch deg at 0.5/1/2 s:",
          [round(float(np.degrees(np.interp(s, tr["t"], tr["q"][:, 2]))), 1) for s in (0.5, 1.0, 2.0)],
          "ID:", [round(float(np.degrees(np.interp(s, idsim["t"], idsim["q"][:, 2]))), 1) for s in (0.5, 1.0, 2.0)])

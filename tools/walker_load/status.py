"""The numbers of docs/gait.md's Status table for the shipped gaits (heel pad): J of the
template and of the plan under the plan's recorded weights, the plan's joint ranges, its
vertical GRF under inverse dynamics (10-ms means, per footstep after the first), the closed
loop from the nominal start (30 footsteps: step, speed, cadence; 10-ms GRF range after 2 T;
joint ranges) and its wall time. Usage: status.py > status.txt"""
import time
import numpy as np
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import CostWeights, footstep_cost, simulate_plan
from bridgewalk_env.gait.template import template_plan
from bridgewalk_env.sim.simulator import WalkSimulator

body = HumanBody.default()
for name in ("normal", "legs-together"):
    plan = load_gait(name)
    w = CostWeights(**plan.meta["optimisation"]["weights"])
    j0, j1 = footstep_cost(template_plan(name, body), body, w), footstep_cost(plan, body, w)
    psi = np.degrees(plan.evaluate(np.linspace(0, plan.period, 400))[0][:, :3])
    sim = simulate_plan(plan, body, 4.0)
    g = sim["grf"][:, :, 1].sum(axis=1) / body.weight
    g10 = g[: len(g) // 10 * 10].reshape(-1, 10).mean(axis=1)
    n = int(round(plan.step_time / 0.01))
    steps = [(g10[k * n:(k + 1) * n].min(), g10[k * n:(k + 1) * n].max()) for k in range(1, 4)]
    ws = WalkSimulator(name)
    ws.reset(); t0 = time.perf_counter(); out = ws.run(30, record=True); wall = time.perf_counter() - t0
    tr = out["trajectory"]; gy = tr["grf"][:, :, 1].sum(axis=1) / body.weight
    settle = int(round(2 * plan.step_time / ws.ctrl_dt))
    q = np.degrees(tr["q"][settle:, 3:6])
    print(f"{name}: J template {j0:.3g} -> plan {j1:.3g}")
    print(f"  plan ranges hip {psi[:,0].min():.0f}..{psi[:,0].max():.0f}, knee {psi[:,1].min():.0f}..{psi[:,1].max():.0f}, ankle {psi[:,2].min():.0f}..{psi[:,2].max():.0f} deg")
    print("  ID vertical GRF per footstep (min/max, BW): " + ", ".join(f"{a:.2f}/{b:.2f}" for a, b in steps))
    print(f"  closed loop: {out['steps_completed']} footsteps, {out['step_length_mean']:.3f} m, {out['speed']:.2f} m/s, {out.get('cadence', 0):.1f} /min; GRF {gy[settle:].min():.2f}..{gy[settle:].max():.2f} BW")
    print(f"  closed-loop ranges hip {q[:,0].min():.0f}..{q[:,0].max():.0f}, knee {q[:,1].min():.0f}..{q[:,1].max():.0f}, ankle {q[:,2].min():.0f}..{q[:,2].max():.0f} deg; wall {wall:.2f} s")

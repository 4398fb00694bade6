"""Legs-together closed-loop acceptance (issue 15): 30 footsteps from the nominal start; per
footstep after the first 4 the longest run with both feet >= 0.3 BW (10-ms means, need
>= 0.1 s), each load handover's 10 -> 90 % time (the receiving foot's share of the total;
need >= 100 ms: no jump faster than that), and 20 perturbed starts (need >= 18)."""
import numpy as np
from bridgewalk_env.sim.simulator import WalkSimulator
sim = WalkSimulator("legs-together")
sim.reset(); out = sim.run(30, record=True); tr = out["trajectory"]
print("nominal", out["steps_completed"], out.get("fall_reason"), "speed", round(out["speed"], 3),
      "step", round(out["step_length_mean"] or 0, 3))
t, f = tr["t"][:len(tr["grf"])], tr["grf"][:, :, 1] / sim.body.weight  # (n, 2) per foot, 10 ms
T = sim.plan.step_time
both = (f >= 0.3).all(axis=1)
runs = []
for k in range(4, int(t[-1] / T)):
    sel = (t >= k * T) & (t < (k + 1) * T); best = run = 0
    for v in both[sel]:
        run = run + 1 if v else 0; best = max(best, run)
    runs.append(best * (t[1] - t[0]))
share = f[:, 0] / np.maximum(f.sum(axis=1), 1e-9)
times = []  # each monotone passage of the right foot's share through 0.1 -> 0.9 or 0.9 -> 0.1
i0 = np.searchsorted(t, 4 * T)
last = None
for i in range(i0, len(share)):
    s = share[i]
    if s <= 0.1 or s >= 0.9:
        side = s >= 0.9
        if last is not None and last[0] != side:
            times.append(t[i] - last[1])
        last = (side, t[i])
print("both >= 0.3 BW per footstep, s: min %.3f median %.3f (need >= 0.1)" % (min(runs), np.median(runs)) if runs else "no footsteps")
# a handover time is from the last sample at one extreme to the first at the other
print("handover 0.1<->0.9 times, s: min %.3f median %.3f (need >= 0.1)" % (min(times), np.median(times)) if times else "no handovers")
ok = sum(sim.reset(seed=s, perturb=True) or sim.run(30)["steps_completed"] >= 30 for s in range(20))
print("perturbed starts completing 30:", ok, "/ 20")

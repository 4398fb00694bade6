"""Inverse dynamics of a gait file: the feet's horizontal forces and the joint torques
(is there a double-support fight, and can the baseline give the torques?).
PYTHONPATH=$PWD python tools/walker_load/id_fight.py GAIT.json [...]"""
import sys, numpy as np
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.gait.inverse_dynamics import simulate_plan
body = HumanBody.default(); W = body.weight
LIMIT = np.array([250.0, 250.0, 200.0, 250.0, 250.0, 200.0])
for path in sys.argv[1:]:
    plan = load_gait(path)
    sim = simulate_plan(plan, body, 8.0)
    g, u = sim["grf"], sim["u"]
    k0 = int(2 * plan.step_time / 1e-3) if False else len(u) // 4  # skip the first 2 footsteps
    g, u = g[k0:], u[k0:]
    fy = g[:, :, 1].reshape(len(g), 2, 2).sum(2); fx = g[:, :, 0].reshape(len(g), 2, 2).sum(2)
    ds = (fy > 0.02 * W).all(1)
    excess = np.maximum(0.0, np.abs(u) - LIMIT)
    print(f"{path}: DS max |Fx| per foot {abs(fx[ds]).max() / W:.2f} BW, DS opposite-push RMS "
          f"{np.sqrt(np.mean(np.minimum(0, -fx[ds, 0] * fx[ds, 1]) ** 0 * (fx[ds, 0] - fx[ds, 1]) ** 2 / 4)) / W:.2f} BW; "
          f"SS max |Fx| {abs(fx[~ds].sum(1)).max() / W:.2f} BW; max |u| hip/knee/ankle "
          f"{abs(u[:, [0, 3]]).max():.0f}/{abs(u[:, [1, 4]]).max():.0f}/{abs(u[:, [2, 5]]).max():.0f} N m; "
          f"time over limits {np.mean(excess.max(1) > 0) * 100:.1f} %")

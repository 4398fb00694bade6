"""How much torso bob does people's joint-angle BAND allow this planar leg at a footstep?

people_reach.py puts people's MEAN angles on the leg. Here every joint may take any angle in
Fukuchi's mean ± k SD (normative/joint_angles.csv) at the instant, and SLSQP finds:

- the highest hip in single support: one leg on a flat foot anywhere in 15–45 % of its stride;
- the lowest hip in double support at a given ankle-to-ankle spacing: the leading leg at 0 %
  of its stride on its heel (toes up), the trailing leg at 50 % on its toe (heel not below the
  toe), both reaching the same hip;

their difference bounds the hip's vertical excursion per footstep of a walk whose angles stay in
the band at those instants. The hip angle is the thigh's world angle less PELVIS_TILT (0: the
model's hip angle is measured from its upright torso and the coverage compares it with the band
as it is; people_reach.py's 11° is the anatomical reading). No knee hyperextension.

PYTHONPATH=$PWD python tools/walker_load/band_reach.py [PELVIS_TILT_DEG]   (-> band_reach.txt)"""
import sys

import numpy as np
from scipy.optimize import minimize

from bridgewalk_env.gait.normative import load_normative
from bridgewalk_env.human import HumanBody

TILT = np.radians(float(sys.argv[1]) if len(sys.argv) > 1 else 0.0)
cfg = HumanBody.default().config
L1, L2 = cfg.length("thigh"), cfg.length("shank")
AH, HEEL, TOE = cfg.ankle_height, -cfg.heel[0], cfg.toe[0]
NM = load_normative()


def band(pct, k):
    """[(lo, hi)] rad of hip, knee, ankle at pct % of the stride; the knee not hyperextended."""
    out = []
    for j in range(3):
        m = np.interp(pct, NM.cycle_percent, NM.angle_mean[:, j])
        s = np.interp(pct, NM.cycle_percent, NM.angle_sd[:, j])
        lo, hi = np.radians(m - k * s), np.radians(m + k * s)
        out.append((lo, min(hi, 0.0)) if j == 1 else (lo, hi))
    return out


def leg(a, contact, tilt=None):
    """(hip height above the ground, ankle behind the hip, foot pitch toes-up) for angles a
    (hip, knee, ankle, rad) of a leg standing on ``contact`` ('heel' or 'toe'); ``tilt`` the
    pelvis tilt (default TILT), rad."""
    thigh = a[0] - (TILT if tilt is None else tilt)
    shank = thigh + a[1]
    foot = shank + a[2]
    dy = L1 * np.cos(thigh) + L2 * np.cos(shank)
    dx = -(L1 * np.sin(thigh) + L2 * np.sin(shank))
    ya = (HEEL * np.sin(foot) if contact == "heel" else -TOE * np.sin(foot)) + AH * np.cos(foot)
    return dy + ya, dx, foot


def single_support_max(k):
    best = (-np.inf, None, None)
    for pct in np.arange(15.0, 46.0):
        b = band(pct, k)
        r = minimize(lambda x: -leg(x, "heel")[0], np.array([(lo + hi) / 2 for lo, hi in b]), bounds=b,
                     constraints=[{"type": "eq", "fun": lambda x: leg(x, "heel")[2]}], method="SLSQP")
        if r.success and -r.fun > best[0]:
            best = (-r.fun, pct, np.degrees(r.x))
    return best


def double_support_min(spacing, k, starts=40):
    b = band(0.0, k) + band(50.0, k)
    cons = [{"type": "eq", "fun": lambda x: leg(x[:3], "heel")[0] - leg(x[3:], "toe")[0]},
            {"type": "eq", "fun": lambda x: leg(x[3:], "toe")[1] - leg(x[:3], "heel")[1] - spacing},
            {"type": "ineq", "fun": lambda x: leg(x[:3], "heel")[2]},
            {"type": "ineq", "fun": lambda x: -leg(x[3:], "toe")[2]}]
    rng = np.random.default_rng(0)
    best = None
    for _ in range(starts):
        x0 = np.array([rng.uniform(lo, hi) for lo, hi in b])
        r = minimize(lambda x: leg(x[:3], "heel")[0], x0, bounds=b, constraints=cons, method="SLSQP")
        if r.success and (best is None or r.fun < best.fun):
            best = r
    return best


if __name__ == "__main__":
    print(f"pelvis tilt {np.degrees(TILT):.0f} deg; thigh {L1:.3f}, shank {L2:.3f}, ankle {AH:.3f} m up, heel {HEEL:.3f}, toe {TOE:.3f} m")
    for k in (2.0, 1.5, 1.0):
        top, pct, ang = single_support_max(k)
        print(f"mean ± {k} SD: highest single-support hip {top:.4f} m (at {pct:.0f} %, angles {np.round(ang, 1)})")
        for d in (0.5225, 0.55, 0.5775, 0.63):
            r = double_support_min(d, k)
            if r is None:
                print(f"  ankles {d:.4f} m apart: no double-support posture inside the band")
                continue
            print(f"  ankles {d:.4f} m apart: lowest double-support hip {r.fun:.4f} m -> at most {100 * (top - r.fun):.1f} cm "
                  f"of hip bob; leading (hip, knee, ankle) {np.round(np.degrees(r.x[:3]), 1)}, trailing {np.round(np.degrees(r.x[3:]), 1)}")

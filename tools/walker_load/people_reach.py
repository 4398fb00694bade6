"""People's joint angles on this body's planar leg: where do the feet go in double support?

At a heel strike (right leg, 0 % of its stride) the other leg is at 50 % of its stride
(pre-swing). Put Fukuchi's mean angles (normative/joint_angles.csv, comfortable speed,
0.65 m steps) on the model's leg (thigh 0.441, shank 0.443 m, ankle 0.07 m above the sole,
heel 0.06 m behind, toe 0.15 m ahead; a planar torso: the thigh's world angle is the hip
angle less the pelvis's anterior tilt, PELVIS_TILT) and read, for each leg, the hip height
above the ground and the horizontal hip-to-ankle distance, the leading foot on its heel and
the trailing one on its toe. Usage: people_reach.py [PELVIS_TILT_DEG]"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from band_reach import NM as nm, leg as leg_geometry  # noqa: E402  (this folder's script: the leg's geometry)

tilt = np.radians(float(sys.argv[1]) if len(sys.argv) > 1 else 11.0)  # Fukuchi/pipboy T05 pelvis tilt ≈ 9-11°


def leg(pct, contact):
    """hip height above the ground and hip-to-ankle x (ankle behind the hip > 0) for the
    leg at pct % of its stride standing on ``contact`` ('heel' or 'toe')."""
    angles = [np.radians(np.interp(pct, nm.cycle_percent, nm.angle_mean[:, j])) for j in range(3)]
    y, dx, foot = leg_geometry(angles, contact, tilt)
    return y, dx, np.degrees(foot), np.degrees(angles[1])


if __name__ == "__main__":
    yl, xl, fl, kl = leg(0.0, "heel"); yt, xt, ft, kt = leg(50.0, "toe")
    print(f"leading leg at heel strike: hip {yl:.3f} m above ground, ankle {-xl:.3f} m ahead, foot pitch {fl:+.1f}°, knee {kl:+.1f}°")
    print(f"trailing leg at 50 %:       hip {yt:.3f} m above ground, ankle {xt:.3f} m behind, foot pitch {ft:+.1f}°, knee {kt:+.1f}°")
    print(f"ankle to ankle {xt - xl:.3f} m (this walker's step 0.55 m; Fukuchi's 0.65 m at 1.71 m body height)")

"""The template's forefoot rocker made from the leg (template option ``pivot_knee``).

With a fixed pitch schedule (heel-off to toe-off, 0 → ``toe_pitch`` on a smoothstep) the
trailing foot's ankle rises whatever the hip does, and the knee takes up the difference:
near a straight knee a centimetre of slack is 18° of flexion, so the template's knee
flexed ≈ 20 % of the stride early in pre-swing (stride 50 %: −35° against people's −8°,
Fukuchi 2018). Here the foot in its forefoot rocker pivots on its toe point only as far as
the leg needs to reach the ankle with people's knee flexion at the same fraction of the
stance; the swing that follows starts from that lift-off pose, its foot at people's ankle
angle on the shank, and fades into the template's swing on a smoothstep.
"""

from __future__ import annotations

import numpy as np

from .template_load import smoothstep

#: foot pitch bounds of the toe pivot, rad: flat (0) to heel up by 85°
PIVOT_PITCH_MIN = -np.radians(85.0)


def people_knee(tpl, tau: np.ndarray) -> np.ndarray:
    """(n,) knee flexion (rad, flexed > 0) of people at the same fraction of the stance as
    the leg at stride phases tau (the normative mean over the cycle, its stance fraction from
    the normative timing); in swing, the value at toe-off."""
    from .normative import load_normative
    from .template import _in_stance, _since_landing

    ref = load_normative()
    stance_percent = 100.0 * ref.timing["stance_fraction"]["mean"]
    t = np.mod(tau, 1.0)
    stance = _in_stance(tpl, t)
    out = np.empty(len(t))
    for i, ti in enumerate(t):
        since = _since_landing(tpl, ti)
        until = min(((s0 - ti) % 1.0) for (s0, _, _) in tpl.swings)
        u = min(1.0, since / (since + until)) if stance[i] else 1.0
        out[i] = -np.interp(u * stance_percent, ref.cycle_percent, ref.angle_mean[:, 1])
    return np.radians(out)


def in_toe_rocker(tpl, tau: np.ndarray) -> np.ndarray:
    """(n,) bool: the foot is in its forefoot rocker (stance, less than the scaled
    ``toe_rocker`` before its lift-off) at stride phases tau."""
    from .template import _in_stance, _rocker_scale, _since_landing

    t = np.mod(tau, 1.0)
    stance = _in_stance(tpl, t)
    out = np.zeros(len(t), dtype=bool)
    for i, ti in enumerate(t):
        since = _since_landing(tpl, ti)
        until = min(((s0 - ti) % 1.0) for (s0, _, _) in tpl.swings)
        k = _rocker_scale(tpl, since + until)
        out[i] = bool(stance[i]) and since >= k * tpl.heel_rocker and until < k * tpl.toe_rocker
    return out


def _toe_to_ankle(pitch, toe):
    """(m, 2) the toe point's offset from the ankle (ankle frame ``toe`` (2,)) rotated by ``pitch`` (m,)."""
    c, s = np.cos(pitch), np.sin(pitch)
    return np.column_stack([c * toe[0] - s * toe[1], s * toe[0] + c * toe[1]])


def pivot_pitch(hip, pivot, toe, depth, reach):
    """(m,) foot pitch in [PIVOT_PITCH_MIN, 0] at which the ankle — the foot pivoting on its
    toe point ``toe`` (ankle frame) held at ``pivot`` (m, 2), sunk by ``depth`` (m,) — lies
    ``reach`` (m,) from ``hip`` (m, 2): flat where the flat foot is within reach, the bound
    where even the heel-up foot is not (bisection: the distance falls as the heel rises)."""
    def distance(p):
        ankle = pivot - _toe_to_ankle(p, toe) - np.column_stack([np.zeros(len(p)), depth])
        return np.hypot(*(hip - ankle).T) - reach

    lo, hi = np.full(len(hip), PIVOT_PITCH_MIN), np.zeros(len(hip))
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        beyond = distance(mid) > 0.0  # still out of reach: raise the heel further
        hi, lo = np.where(beyond, mid, hi), np.where(beyond, lo, mid)
    return np.where(distance(np.zeros(len(hip))) <= 0.0, 0.0, 0.5 * (lo + hi))


def pivot_feet(tpl, tau, feet, hip, reach, depths, cfg):
    """The template's feet with the forefoot rocker made for the hip path.

    feet : per leg (ankle (n, 2), pitch (n,)), the template's, in one ground frame;
    hip : (n, 2); reach : per leg (n,) hip-to-ankle distance at people's knee, m;
    depths : per leg (n,) sole depth, m, or 0. Returns the same structure.
    """
    from .template import _leg_ik

    toe = np.array(cfg.toe)
    out = []
    for f, shift in enumerate((0.0, 0.5)):
        ankle, pitch = feet[f][0].copy(), feet[f][1].copy()
        rocker = in_toe_rocker(tpl, tau + shift)
        depth = np.broadcast_to(np.asarray(depths[f], dtype=float), (len(tau),))
        pivot = ankle + _toe_to_ankle(pitch, toe)
        p = pivot_pitch(hip[rocker], pivot[rocker], toe, depth[rocker], reach[f][rocker])
        ankle[rocker] = pivot[rocker] - _toe_to_ankle(p, toe)
        pitch[rocker] = p
        t = np.mod(tau + shift, 1.0)
        for (s0, s1, _) in tpl.swings:  # the swing after each rocker starts where it ends
            last = np.flatnonzero(rocker & (np.mod(s0 - t, 1.0) < 0.5))
            if len(last) == 0:
                continue
            j = last[np.argmin(np.mod(s0 - t[last], 1.0))]  # the rocker sample nearest the lift-off
            swing = (t > s0) & (t < s1)
            u = (t[swing] - s0) / (s1 - s0)
            fade = 1.0 - smoothstep(u)
            ankle[swing] += fade[:, None] * (ankle[j] - feet[f][0][j])
            # the swinging foot: from the lift-off pitch at people's ankle angle on the shank,
            # on a smoothstep into the template's swing pitch (its landing pitch)
            _, shank = _leg_ik(hip[swing], ankle[swing], cfg.length("thigh"), cfg.length("shank"))
            people = shank + _people_ankle_in_swing(u)
            people += pitch[j] - people[np.argmin(u)]
            pitch[swing] = fade * people + (1.0 - fade) * feet[f][1][swing]
        out.append((ankle, pitch))
    return out


def _people_ankle_in_swing(u: np.ndarray) -> np.ndarray:
    """(m,) people's mean ankle angle (rad, dorsiflexion +) at swing fractions u in [0, 1]
    (toe-off to heel strike of the normative cycle)."""
    from .normative import load_normative

    ref = load_normative()
    stance_percent = 100.0 * ref.timing["stance_fraction"]["mean"]
    return np.radians(np.interp(stance_percent + u * (100.0 - stance_percent), ref.cycle_percent, ref.angle_mean[:, 2]))

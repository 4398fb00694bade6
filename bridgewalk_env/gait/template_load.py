"""The load side of the kinematic template: how the body's vertical load is shared between
the feet and sinks them into their pads, the centre of pressure it gives, the forward path
whose ground force points at the centre of mass, and people's load as the template's load
(:mod:`bridgewalk_env.gait.template` options ``pad_compression``, ``force_through_com``,
``share_hold``, ``people_load``). Pure array functions of the template's feet and hip path.
"""

from __future__ import annotations

import numpy as np

__all__ = ["LOAD_HARMONICS", "PAD_ITERATIONS", "centre_of_pressure", "com_x_through_cop", "held_bump", "held_smooth",
           "people_bob", "people_forces", "periodic_derivative", "smoothstep", "sole_depth"]

#: passes of the pad-compression loop (depths from the hip curve, the hip curve from the
#: lowered feet)
PAD_ITERATIONS = 3
#: harmonics per stride of the centre of mass's height kept for the load (≈ 9 Hz at a
#: 1.1-s stride: walking forces have little above the 4th-5th harmonic of the pace)
LOAD_HARMONICS = 10


def smoothstep(s):
    """C¹ ramp 0 → 1 on [0, 1] (smoothstep)."""
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


def held_smooth(u: float, hold: float) -> float:
    """0 → 1 over u in [0, 1]: a smoothstep to ½ over the first (1 − hold)/2, ½ over the
    middle ``hold``, a smoothstep to 1 over the last (1 − hold)/2 (``hold`` 0: one smoothstep)."""
    if hold <= 0.0:
        return float(smoothstep(u))
    ramp = 0.5 * (1.0 - hold)
    if u < ramp:
        return 0.5 * float(smoothstep(u / ramp))
    if u > 1.0 - ramp:
        return 0.5 + 0.5 * float(smoothstep((u - (1.0 - ramp)) / ramp))
    return 0.5


def held_bump(u: float, hold: float) -> float:
    """0 → 1 → 0 over u in [0, 1]: sin²(π u) (``hold`` 0), else :func:`held_smooth`'s rise
    to its hold, mirrored about u = ½ and doubled (a smoothstep up over the first
    (1 − hold)/2, 1 over the middle ``hold``, a smoothstep down over the last)."""
    if hold <= 0.0:
        return float(np.sin(np.pi * u) ** 2)
    return 2.0 * held_smooth(min(u, 1.0 - u), hold)


def sole_depth(load, pitch, stiffness: float, length: float):
    """Depth (n,) of a foot's lowest contact point below the surface under ``load`` (n,) N,
    the foot pitched by ``pitch`` (n,) rad, its heel and toe points ``length`` (m) apart,
    each a spring of ``stiffness`` (N/m): the lowest point alone while load / k is less
    than the other point's height above it (length·|sin pitch|), both beyond (the static
    deflection; the damper carries nothing at rest)."""
    lift = length * np.abs(np.sin(pitch))
    single = load / stiffness
    return np.where(single <= lift, single, 0.5 * (single + lift))


def centre_of_pressure(cfg, ankles, pitches, stiffness: float) -> np.ndarray:
    """(n,) x of the centre of pressure of both feet's heel and toe springs, the ankles at
    ``ankles`` (n, 2) and the feet pitched by ``pitches`` (n,) (ankle frame points
    ``cfg.heel`` / ``cfg.toe`` rotated by the pitch; a point below y = 0 pushes with
    k × its depth)."""
    moment = force = 0.0
    for ankle, pitch in zip(ankles, pitches):
        c, s = np.cos(pitch), np.sin(pitch)
        for px, py in (cfg.heel, cfg.toe):
            x = ankle[:, 0] + c * px - s * py
            f = stiffness * np.maximum(0.0, -(ankle[:, 1] + s * px + c * py))
            moment, force = moment + f * x, force + f
    return moment / force


def com_x_through_cop(g_eff, cop, height, advance: float, period: float, extra=None) -> np.ndarray:
    """(n,) forward path of the centre of mass over one stride for which the ground force
    points at it: ẍ = g_eff (x − x_cop) / height (+ ``extra``, m/s²: the moment the legs'
    swinging needs, L̇ / (M height)), periodic up to ``advance`` per ``period``
    (x(t + period) = x(t) + advance). The linear periodic boundary problem on the n uniform
    samples (central differences), solved directly.

    Parameters
    ----------
    g_eff : (n,) array
        Vertical ground force per body mass, m/s².
    cop, height : (n,) arrays
        Centre of pressure x and the centre of mass's height above the ground, m.
    """
    n = len(cop)
    h2 = (period / n) ** 2
    lam = g_eff / height
    A = np.zeros((n, n))
    i = np.arange(n)
    A[i, i] = -2.0 - h2 * lam
    A[i, (i + 1) % n] += 1.0
    A[i, (i - 1) % n] += 1.0
    b = -h2 * lam * cop + (0.0 if extra is None else h2 * np.asarray(extra))
    b[0] += advance  # x_{-1} = x_{n-1} - advance
    b[-1] -= advance  # x_n = x_0 + advance
    return np.linalg.solve(A, b)


def people_forces(tpl, tau: np.ndarray) -> np.ndarray:
    """(n, 2) people's vertical force on the right and the left foot (body weights; the
    normative mean per-foot curve at the same fraction of the foot's stance, 0 in swing)
    at stride phases tau, for a gait of one swing per stride."""
    from .normative import load_normative

    ref = load_normative()
    (s0, s1, _), = tpl.swings
    stance = 1.0 - (s1 - s0)
    out = np.zeros((len(tau), 2))
    for f, shift in enumerate((0.0, 0.5)):
        u = np.mod(tau + shift - s1, 1.0) / stance  # fraction of the stance since landing
        out[:, f] = np.where(u <= 1.0, np.interp(100.0 * u, ref.stance_percent, ref.force_mean), 0.0)
    return out


def people_bob(force: np.ndarray, gravity: float, period: float) -> np.ndarray:
    """(n,) zero-mean vertical path, m, of a body whose total vertical ground force over one
    period (s) is ``force`` (n,) scaled to a mean of one body weight: ÿ = g (F / F̄ − 1),
    integrated twice (:func:`periodic_derivative` of order −2)."""
    return periodic_derivative(gravity * (force / force.mean() - 1.0), period, -2)


def periodic_derivative(x: np.ndarray, period: float, order: int, harmonics: int | None = None) -> np.ndarray:
    """(n,) the ``order``-th time derivative of the periodic samples x (n,) over one period
    (s), in the frequency domain (× (iω)^order), keeping only the first ``harmonics``
    harmonics if given; a negative order integrates (the mean dropped)."""
    n = len(x)
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, d=period / n)
    spec = np.fft.rfft(x)
    if harmonics is not None:
        spec[harmonics + 1:] = 0.0
    if order < 0:
        spec[0] = 0.0
        spec[1:] *= (1j * omega[1:]) ** order
    else:
        spec *= (1j * omega) ** order
    return np.fft.irfft(spec, n)

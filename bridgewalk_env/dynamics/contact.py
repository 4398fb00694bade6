"""Foot contact: the paper's unilateral spring-damper with regularised Coulomb friction.

Per contact point (paper eqs. 4-6), with y_rel, ẏ_rel, ẋ_rel the point's height and
velocities relative to the surface under it (rigid ground, or the moving deck):

- normal: R_y = -k y_rel - b ẏ_rel while penetrating (y_rel < 0), clamped at R_y >= 0
  so the ground never pulls; R_y = 0 above the surface;
- friction: R_x = -μ |R_y| sign(ẋ_rel) (eq. 5) for |ẋ_rel| >= v0, and the paper's
  linear law R_x = -g μ |R_y| ẋ_rel (eq. 6) below, with g = 1/v0 so the two agree at
  the switch (continuous, monotone in ẋ_rel).

**Hunt–Crossley option** (``ContactParameters.hunt_crossley`` = c_hc, s/m; 0 by default):
the damper becomes b + c_hc·k·|y_rel|, so R_y = k|y_rel|(1 − c_hc ẏ_rel) − b ẏ_rel
(Hunt & Crossley 1975; gait2d's law, Ackermann & van den Bogert 2010, with a linear
spring). With b = 0 its damping vanishes at first touch, so a landing foot feels no
force jump, and the no-pull clamp still holds. It is the same clipped-linear damper
with a coefficient that depends on the (explicit) penetration, so the implicit step
treats it unchanged.

Both velocity-dependent pieces are instances of one monotone law,
:func:`clipped_linear` (f = clip(c − d·s, lo, hi)), which the integrator treats
implicitly through its convex potential :func:`clipped_linear_potential`;
:func:`contact_force` combines them into the paper's law.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = [
    "clipped_linear",
    "clipped_linear_potential",
    "contact_force",
    "contact_forces",
    "damper_force",
    "friction_force",
]


@njit(cache=True)
def clipped_linear(c, d, lo, hi, s):
    """Force f(s) = clip(c − d·s, lo, hi) and its slope df/ds (d >= 0, lo <= hi).

    Every velocity-dependent force of the model has this shape: the contact damper
    (c = 0, d = b, lo = −spring, hi = ∞), the regularised friction (c = 0, d = μN/v0,
    lo = −μN, hi = μN) and a joint PD torque with its limit (c = u_ff + Kp e + Kd ψ̇_ref,
    d = Kd, lo = −u_max, hi = u_max). It is monotone non-increasing in s.
    """
    f = c - d * s
    if f > hi:
        return hi, 0.0
    if f < lo:
        return lo, 0.0
    return f, -d


@njit(cache=True)
def clipped_linear_potential(c, d, lo, hi, s):
    """P(s) with P' = −f for :func:`clipped_linear`: convex and continuous (defined up to a constant)."""
    if d <= 0.0:
        f = min(max(c, lo), hi)
        return -f * s
    s1 = (c - hi) / d  # f = hi below s1
    s2 = (c - lo) / d  # f = lo above s2
    if s < s1:
        return -c * s1 + 0.5 * d * s1 * s1 - hi * (s - s1)
    if s > s2:
        return -c * s2 + 0.5 * d * s2 * s2 - lo * (s - s2)
    return -c * s + 0.5 * d * s * s


@njit(cache=True)
def damper_force(spring, s, b):
    """Damper part of R_y with the no-pull clamp, and its slope d/ds.

    With spring = -k y_rel >= 0 the spring part, the total spring - b s must stay
    >= 0: the damper force is clip(-b s, -spring, ∞). Monotone non-increasing in s.

    Parameters
    ----------
    spring : float
        Spring force -k y_rel, N (>= 0; 0 when not penetrating).
    s : float
        Normal relative velocity ẏ_rel, m/s.
    b : float
        Damping coefficient, N·s/m.

    Returns
    -------
    force, slope : float
    """
    if spring <= 0.0:
        return 0.0, 0.0
    return clipped_linear(0.0, b, -spring, np.inf, s)


@njit(cache=True)
def friction_force(normal, s, mu, v0):
    """Friction R_x for normal load ``normal`` at slip ``s`` (eqs. 5-6), and d/ds.

    R_x = clip(-g μ N s, -μN, μN) with g = 1/v0: eq. 6 for |s| <= v0, eq. 5 beyond.

    Parameters
    ----------
    normal : float
        |R_y|, N.
    s : float
        Slip velocity ẋ_rel, m/s.
    mu : float
        Coulomb coefficient.
    v0 : float
        Edge of the linear zone, m/s (g = 1/v0).

    Returns
    -------
    force, slope : float
    """
    limit = mu * normal
    return clipped_linear(0.0, limit / v0, -limit, limit, s)


@njit(cache=True)
def contact_force(y_rel, ydot_rel, xdot_rel, k, b, mu, v0, hc=0.0):
    """The contact law for one point: (R_x, R_y), N (the paper's with ``hc`` = 0).

    Parameters
    ----------
    y_rel : float
        Height above the surface, m (negative = penetration).
    ydot_rel, xdot_rel : float
        Velocity relative to the surface, m/s.
    k, b, mu, v0 : float
        Stiffness N/m, damping N·s/m, friction coefficient, slip velocity m/s.
    hc : float
        Hunt–Crossley coefficient, s/m: the damping is b + hc·k·|y_rel| (0: eq. 4).
    """
    if y_rel >= 0.0:
        return 0.0, 0.0
    spring = -k * y_rel
    fd, _ = damper_force(spring, ydot_rel, b + hc * spring)
    ry = spring + fd
    rx, _ = friction_force(ry, xdot_rel, mu, v0)
    return rx, ry


def contact_forces(y_rel, ydot_rel, xdot_rel, params) -> np.ndarray:
    """Vectorised :func:`contact_force` for arrays of points.

    Parameters
    ----------
    y_rel, ydot_rel, xdot_rel : array_like, shape (n,)
        Relative height and velocities of n contact points.
    params : ContactParameters

    Returns
    -------
    (n, 2) array of (R_x, R_y), N.
    """
    y = np.atleast_1d(np.asarray(y_rel, dtype=float))
    yd = np.broadcast_to(np.asarray(ydot_rel, dtype=float), y.shape)
    xd = np.broadcast_to(np.asarray(xdot_rel, dtype=float), y.shape)
    out = np.empty(y.shape + (2,))
    for i in np.ndindex(y.shape):
        out[i] = contact_force(
            y[i], yd[i], xd[i], params.stiffness, params.damping, params.friction, params.slip_velocity,
            params.hunt_crossley)
    return out

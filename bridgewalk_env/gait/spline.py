"""The planned footstep (paper eq. 11): joint angles as C²-periodic cubic splines.

One leg's three joint angles (hip, knee, ankle) are periodic cubic splines over a
stride of two footsteps, through supporting points B_mi at fixed stride phases. The
other leg runs the same splines half a stride later — the paper's "the next footstep
is the same with left and right swapped" — so both legs come from one description and
the plan is periodic across steps by construction.

Time origin: t = 0 is the start of a footstep whose leading leg is the right one.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numba import njit
from scipy.interpolate import CubicSpline

from ..config import check_positive
from ..human.anthropometry import ContactParameters
from ..human.similarity import Similarity

__all__ = ["GaitPlan", "plan_eval", "TORSO_STATE"]

#: the initial torso state that completes a plan: y2 (m), φ2 (rad), ẋ2, ẏ2 (m/s), φ̇2 (rad/s)
TORSO_STATE = ("y2", "phi2", "x2_dot", "y2_dot", "phi2_dot")


@dataclass(frozen=True, eq=False)
class GaitPlan:
    """A periodic footstep plan.

    Attributes
    ----------
    name : str
        'normal' or 'legs-together' (or any label).
    step_time : float
        Duration T of one footstep, s (the stride is 2T).
    phases : (K,) array
        Stride phases in [0, 1) of the supporting points, ascending, phases[0] = 0.
    points : (K, 3) array
        Supporting points B_mi: hip, knee, ankle angle of the right leg at each phase, rad.
    torso : (5,) array
        Initial torso state (see ``TORSO_STATE``) at t = 0; x2 starts at 0.
    step_length : float
        The footstep length the plan is meant for, m.
    touchdowns : tuple of float
        Stride phases at which the right foot lands (the left half a stride later);
        used by the baseline's phase reset.
    """

    name: str
    step_time: float
    phases: np.ndarray
    points: np.ndarray
    torso: np.ndarray
    step_length: float = 0.55
    touchdowns: tuple[float, ...] = (0.0,)
    meta: dict[str, Any] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        phases = np.asarray(self.phases, dtype=float)
        points = np.asarray(self.points, dtype=float)
        torso = np.asarray(self.torso, dtype=float)
        if not (self.step_time > 0 and np.isfinite(self.step_time)):
            raise ValueError(f"step_time must be > 0 s, got {self.step_time}")
        if phases.ndim != 1 or len(phases) < 4 or phases[0] != 0.0 or np.any(np.diff(phases) <= 0) or phases[-1] >= 1:
            raise ValueError(f"phases must be ascending in [0, 1) starting at 0, at least 4; got {phases}")
        if points.shape != (len(phases), 3) or not np.all(np.isfinite(points)):
            raise ValueError(f"points must be a finite ({len(phases)}, 3) array, got shape {points.shape}")
        if torso.shape != (5,) or not np.all(np.isfinite(torso)):
            raise ValueError(f"torso must be a finite (5,) array {TORSO_STATE}, got {torso}")
        if not (self.step_length > 0 and np.isfinite(self.step_length)):
            raise ValueError(f"step_length must be > 0 m, got {self.step_length}")
        if any(not 0.0 <= t < 1.0 for t in self.touchdowns):
            raise ValueError(f"touchdowns must be stride phases in [0, 1), got {self.touchdowns}")
        object.__setattr__(self, "phases", phases)
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "torso", torso)

    # ------------------------------------------------------------------ splines
    @property
    def period(self) -> float:
        """Stride duration 2T, s."""
        return 2.0 * self.step_time

    def spline(self) -> CubicSpline:
        """The right leg's periodic cubic spline of (hip, knee, ankle) over one stride."""
        x = np.append(self.phases, 1.0) * self.period
        y = np.vstack([self.points, self.points[:1]])
        return CubicSpline(x, y, bc_type="periodic")

    def kernel_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(breaks (K+1,), coefs (4, K, 3)) of the spline for :func:`plan_eval`."""
        s = self.spline()
        return np.ascontiguousarray(s.x), np.ascontiguousarray(s.c)

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Planned ψ, ψ̇, ψ̈ of all six joints at times ``t``.

        Parameters
        ----------
        t : float or (n,) array, s

        Returns
        -------
        psi, psid, psidd : (n, 6) arrays (or (6,) for scalar t)
        """
        t = np.asarray(t, dtype=float)
        s = self.spline()
        out = []
        for d in range(3):
            right = s(np.mod(t, self.period), d)
            left = s(np.mod(t + self.step_time, self.period), d)
            out.append(np.concatenate([right, left], axis=-1))
        return tuple(out)

    # ------------------------------------------------------------ parameters
    def with_parameters(self, x) -> "GaitPlan":
        """A copy with supporting points and torso state from the flat vector ``x``.

        ``x`` = [points.ravel() (3K), torso (5)] — the optimisation variables.
        """
        x = np.asarray(x, dtype=float)
        k = self.points.size
        return replace(self, points=x[:k].reshape(self.points.shape), torso=x[k:k + 5])

    @property
    def parameters(self) -> np.ndarray:
        """The flat vector of :meth:`with_parameters`."""
        return np.concatenate([self.points.ravel(), self.torso])

    # ------------------------------------------------------------ similarity
    def scaled(self, similarity: Similarity, pace_ratio: float = 1.0) -> "GaitPlan":
        """The plan of a dynamically similar walker (:class:`~bridgewalk_env.human.similarity.Similarity`):
        the same joint angles at the same stride phases, the footstep T·√λ and a·λ, the torso
        height ·λ, speeds ·√λ and pitch rate /√λ; the record's foot model scaled as the body's
        contact law is (:meth:`Similarity.contact`), so that :func:`~.library.check_foot_model`
        accepts it on the scaled body.

        ``pace_ratio`` r > 0 then walks it r times faster (T / r, rates · r, the same angles and
        step length): the family's way to reach a pace just off its anchors
        (:mod:`bridgewalk_env.gait.family`). μ = λ = r = 1 returns the plan itself.
        """
        r = check_positive("pace_ratio", pace_ratio)
        if similarity.identity and r == 1.0:
            return self
        y, phi, xd, yd, phid = self.torso
        torso = np.array([y * similarity.length, phi, xd * similarity.velocity * r, yd * similarity.velocity * r,
                          phid * similarity.rate * r])
        meta = dict(self.meta)
        record = dict(meta.get("optimisation", {}))
        if "foot_model" in record:
            fm = dict(record["foot_model"])
            c = similarity.contact(ContactParameters(fm["stiffness"], fm["damping"], fm["friction"],
                                                     fm["slip_velocity"], fm["hunt_crossley"]))
            fm.update(stiffness=c.stiffness, damping=c.damping, slip_velocity=c.slip_velocity,
                      hunt_crossley=c.hunt_crossley)
            record["foot_model"] = fm
            meta["optimisation"] = record
        return replace(self, step_time=self.step_time * similarity.time / r,
                       step_length=self.step_length * similarity.length, torso=torso, meta=meta)

    # ------------------------------------------------------------ (de)serialise
    def to_dict(self) -> dict[str, Any]:
        """Plain data (angles in degrees for readability)."""
        return {
            "name": self.name,
            "step_time": self.step_time,
            "step_length": self.step_length,
            "phases": self.phases.tolist(),
            "points_deg": {"hip": np.degrees(self.points[:, 0]).tolist(),
                           "knee": np.degrees(self.points[:, 1]).tolist(),
                           "ankle": np.degrees(self.points[:, 2]).tolist()},
            "torso": dict(zip(TORSO_STATE, self.torso.tolist())),
            "touchdowns": list(self.touchdowns),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any], meta: dict[str, Any] | None = None) -> "GaitPlan":
        """Inverse of :meth:`to_dict`; a missing key raises ``KeyError`` naming it."""
        pts = np.radians(np.column_stack([d["points_deg"][j] for j in ("hip", "knee", "ankle")]))
        torso = np.array([d["torso"][k] for k in TORSO_STATE], dtype=float)
        return cls(d["name"], float(d["step_time"]), np.asarray(d["phases"], float), pts, torso,
                   float(d["step_length"]), tuple(float(v) for v in d["touchdowns"]), dict(meta or {}))


@njit(cache=True)
def _leg_eval(tau, breaks, coefs, psi, psid, psidd, offset):
    n = breaks.shape[0] - 1
    i = 0
    lo, hi = 0, n - 1
    while lo < hi:  # last break <= tau
        mid = (lo + hi + 1) // 2
        if breaks[mid] <= tau:
            lo = mid
        else:
            hi = mid - 1
    i = lo
    d = tau - breaks[i]
    for j in range(3):
        c0, c1, c2, c3 = coefs[0, i, j], coefs[1, i, j], coefs[2, i, j], coefs[3, i, j]
        psi[offset + j] = ((c0 * d + c1) * d + c2) * d + c3
        psid[offset + j] = (3.0 * c0 * d + 2.0 * c1) * d + c2
        psidd[offset + j] = 6.0 * c0 * d + 2.0 * c1


@njit(cache=True)
def plan_eval(t, breaks, coefs, step_time, psi, psid, psidd):
    """Planned ψ, ψ̇, ψ̈ (6,) of both legs at time t (compiled twin of GaitPlan.evaluate).

    Parameters
    ----------
    t : float
        Time since the start of a right-leading footstep, s.
    breaks : (K+1,) array
    coefs : (4, K, 3) array
        From :meth:`GaitPlan.kernel_arrays`.
    step_time : float
        T, s (the stride is 2T).
    psi, psid, psidd : (6,) arrays, written
    """
    period = 2.0 * step_time
    tau = t - period * np.floor(t / period)
    _leg_eval(tau, breaks, coefs, psi, psid, psidd, 0)
    tau = t + step_time
    tau = tau - period * np.floor(tau / period)
    _leg_eval(tau, breaks, coefs, psi, psid, psidd, 3)

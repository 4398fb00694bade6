"""Python-level driver of the body kernels: the body alone on rigid ground.

:class:`BodySimulator` owns a state (q, q̇), the compiled model and a workspace; one
call of :meth:`BodySimulator.run` is one compiled call for any number of substeps.
The coupled man-bridge simulator builds on the same kernels.
"""

from __future__ import annotations

import numpy as np

from ..config import check_positive
from ..human.body import HumanBody, _as_vector
from . import integrator as K
from .events import fall_reason

__all__ = ["BodySimulator", "body_model", "joint_law", "DEFAULT_DT", "STAND_KP", "STAND_KD"]

#: default physics substep, s (see the scheme in :mod:`bridgewalk_env.dynamics.integrator`)
DEFAULT_DT = 1e-3
#: quiet standing by joint PD around the upright pose (ψ = 0): three joints in series must beat
#: the toppling stiffness m g h ≈ 736 N m/rad of a 75-kg body with its COM 1 m up
STAND_KP = 2000.0  # N m/rad
STAND_KD = 100.0  # N m s/rad


def body_model(body: HumanBody, gravity: float | None = None) -> K.BodyModel:
    """The flat kernel description of ``body`` (optionally with another gravity)."""
    return body.tree if gravity is None else body.tree._replace(gravity=float(gravity))


def joint_law(u_ff=None, psi_ref=None, psid_ref=None, kp=None, kd=None, u_max=None) -> np.ndarray:
    """Pack the joint law of eq. 13 for the kernels: (6, 6) rows u_ff, ψ_ref, ψ̇_ref, Kp, Kd, u_max.

    Every argument is (6,) per joint; defaults 0 (u_max: no limit). Gains and limits
    must be >= 0.
    """
    ctrl = np.zeros((6, 6))
    ctrl[5] = np.inf
    for row, (name, value) in enumerate((("u_ff", u_ff), ("psi_ref", psi_ref), ("psid_ref", psid_ref),
                                         ("kp", kp), ("kd", kd))):
        if value is not None:
            ctrl[row] = _as_vector(name, value, 6)
    if u_max is not None:
        u_max = np.asarray(u_max, dtype=float)
        if u_max.shape != (6,) or np.isnan(u_max).any():
            raise ValueError(f"u_max must have shape (6,) and no NaN, got {u_max!r}")
        ctrl[5] = u_max
    for row, name in ((3, "kp"), (4, "kd"), (5, "u_max")):
        if (ctrl[row] < 0).any():
            raise ValueError(f"{name} must be >= 0 for every joint, got {ctrl[row]}")
    return ctrl


class BodySimulator:
    """The body on a flat surface (rigid level ground at y = 0 by default), compiled kernels.

    Parameters
    ----------
    body : HumanBody
    dt : float
        Physics substep, s (> 0; default 1 ms).
    gravity : float, optional
        Override the body's gravity (e.g. 0 for a free chain).
    surface_height, surface_speed : float
        A flat surface at constant height (m) sliding along x at constant speed (m/s),
        e.g. to check that only motion relative to the surface enters the contact law.
    """

    def __init__(self, body: HumanBody, dt: float = DEFAULT_DT, gravity: float | None = None,
                 surface_height: float = 0.0, surface_speed: float = 0.0):
        self.body = body
        self.dt = check_positive("dt", dt)
        self.model = body_model(body, gravity)
        self.work = K.new_workspace()
        self.surface = np.zeros((4, 3))
        self.surface[:, 0] = float(surface_height)
        self.surface[:, 1] = float(surface_speed)
        self.q = body.standing_q()
        self.qd = np.zeros(9)
        self.t = 0.0
        self.grf = np.zeros((4, 2))
        self.u_mean = np.zeros(6)

    def reset(self, q, qd=None) -> None:
        """Set the state; q (9,), qd (9,) default zero."""
        self.q = _as_vector("q", q, 9).copy()
        self.qd = np.zeros(9) if qd is None else _as_vector("qd", qd, 9).copy()
        self.t = 0.0
        self.grf[:] = 0.0
        self.u_mean[:] = 0.0

    def run(self, n: int, u_ff=None, psi_ref=None, psid_ref=None, kp=None, kd=None, u_max=None,
            u_held=None) -> None:
        """Advance n substeps under eq. 13 with references and gains held (all (6,); default 0, no limit).

        ``u_held`` (6,), N·m: joint torques held in the explicit step E beside gravity
        (:func:`~bridgewalk_env.dynamics.integrator.substep`'s ``held``: a static load such as
        quiet standing's, :mod:`bridgewalk_env.control.stand`), outside eq. 13's limits.

        Raises
        ------
        FloatingPointError
            If the state becomes non-finite (or the mass matrix singular); the state is
            left at the last finite values.
        """
        if int(n) != n or n < 0:
            raise ValueError(f"n must be a non-negative integer, got {n!r}")
        ctrl = joint_law(u_ff, psi_ref, psid_ref, kp, kd, u_max)
        held = np.zeros(6) if u_held is None else _as_vector("u_held", u_held, 6)
        q, qd = self.q.copy(), self.qd.copy()
        status = K.run_surface(q, qd, int(n), self.dt, ctrl, self.surface, self.model, self.work, self.grf,
                                self.u_mean, held)
        if status != K.OK:
            raise FloatingPointError(f"body simulation failed at t = {self.t:.4f} s: {K.STATUS_MESSAGES[status]}")
        self.q, self.qd = q, qd
        self.t += n * self.dt

    def record(self, duration: float, record_dt: float = 0.01, **law) -> dict[str, np.ndarray]:
        """Simulate ``duration`` s under a held joint law, sampling every ``record_dt`` s.

        Parameters
        ----------
        duration, record_dt : float
            s; record_dt must be a whole number of physics steps.
        **law
            Arguments of :meth:`run` (u_ff, psi_ref, psid_ref, kp, kd, u_max, u_held).

        Returns
        -------
        dict with the DESIGN.md trajectory arrays ``t (n,)``, ``q (n, 9)``, ``qd (n, 9)``,
        ``u (n, 6)``, ``grf (n, 2, 2)`` (right, left foot × Fx, Fy: mean surface force on
        each foot over the preceding interval) and ``deck_y (n, 2)`` (zero: rigid ground),
        plus ``fall_reason`` (str, empty if none); stops at a fall.
        """
        check_positive("duration", duration)
        n_sub = int(round(check_positive("record_dt", record_dt) / self.dt))
        if n_sub < 1 or abs(n_sub * self.dt - record_dt) > 1e-9:
            raise ValueError(f"record_dt must be a positive multiple of dt = {self.dt}, got {record_dt}")
        n = int(round(duration / record_dt))
        out = {k: [] for k in ("t", "q", "qd", "u", "grf")}
        reason = None
        for _ in range(n + 1):
            out["t"].append(self.t)
            out["q"].append(self.q.copy())
            out["qd"].append(self.qd.copy())
            out["u"].append(self.u_mean.copy())
            out["grf"].append(self.grf.reshape(2, 2, 2).sum(axis=1))
            reason = fall_reason(self.body, self.q, float(self.surface[0, 0]))
            if reason or len(out["t"]) > n:
                break
            self.run(n_sub, **law)
        traj = {k: np.array(v) for k, v in out.items()}
        traj["deck_y"] = np.zeros((len(traj["t"]), 2))
        traj["fall_reason"] = np.array(reason or "")
        return traj

    def energy(self) -> float:
        """Current kinetic + potential energy, J (with the simulator's gravity)."""
        H = self.body.mass_matrix(self.q)
        pos = self.body.physical_coordinates(self.q).reshape(7, 3)[:, 1]
        return float(0.5 * self.qd @ H @ self.qd + self.model.gravity * (self.body.tree.mass @ pos))

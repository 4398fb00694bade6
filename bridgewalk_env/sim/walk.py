"""The compiled walking loop: body + contact + baseline controller (+ reduced bridge).

One call advances ``n`` physics substeps. Per substep:

1. the surface under each contact point: the deck (:func:`deck_surface`) where the
   point is over the bridge, rigid ground elsewhere;
2. the joint law of eq. 13 around the planned gait at the current time — feed-forward
   torque from the inverse dynamics of the plan, PD on the planned ψ, ψ̇, the balance
   terms of the baseline, plus the residual torque — clipped at the torque limits, and
   the body substep (:func:`bridgewalk_env.sim.kernels.substep`);
3. the contact forces, equal and opposite, onto the deck as modal loads
   (:func:`modal_step_reactions`), and the exact modal step of the bridge.

Rigid ground is the same loop with a bridge of zero modes.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..bridge.kernels import deck_point, deck_surface, deck_surface_at, modal_step_reactions
from ..gait.spline import plan_eval
from .kernels import N_CONTACT, N_JOINTS, OK, _body_kinematics, _contact_kinematics, substep

__all__ = ["walk", "uff_eval", "GAIN_ROWS", "CTRL_STATE_SIZE"]

#: controller state carried between calls: the two feet's unloaded times (phase reset)
#: and the last substep's contact force on the four points (balance terms)
CTRL_STATE_SIZE = 2 + 2 * N_CONTACT

#: rows of the ``gains`` array: Kp, Kd, u_max per joint; then the balance gains in
#: row 3: torso pitch Kp (N m/rad) and Kd (N m s/rad), swing-hip COM-velocity gain
#: (rad per m/s), the planned forward speed (m/s), and 1 to hold the torso at the plan's
#: pitch instead of upright (``BalanceGains.plan_torso``)
GAIN_ROWS = ("kp", "kd", "u_max", "balance")


@njit(cache=True, _nrt=False)
def uff_eval(t, uff, step_time, out):
    """Feed-forward torques (6,) at plan time t from a one-leg stride table.

    Parameters
    ----------
    t : float
        Plan time, s.
    uff : (n_tab, 5) array
        Right leg's hip, knee, ankle torque over one stride, sampled uniformly (columns
        3, 4: the plan's torso pitch and rate, read by :func:`torso_ref_eval`).
    step_time : float
        T, s; the left leg runs the table half a stride (T) later.
    out : (6,) array, written
    """
    for leg in range(2):
        i0, i1, f = _table_index(t + leg * step_time, uff.shape[0], 2.0 * step_time)
        for j in range(3):
            out[3 * leg + j] = (1.0 - f) * uff[i0, j] + f * uff[i1, j]


@njit(cache=True, _nrt=False)
def _table_index(t, n_tab, period):
    """Rows (i0, i1) and weight f of linear interpolation at time t in a periodic table
    of n_tab uniform samples over ``period``."""
    s = (t - period * np.floor(t / period)) / period * n_tab
    i = int(np.floor(s))
    return i % n_tab, (i + 1) % n_tab, s - i


@njit(cache=True, _nrt=False)
def torso_ref_eval(t, uff, step_time):
    """The plan's torso pitch and pitch rate (rad, rad/s) at plan time t, from columns 3
    and 4 of the stride table (one footstep of the torso under inverse dynamics, repeated:
    periodic to the plan's J, it steps by ≈ 0.5° at each footstep for legs-together)."""
    i0, i1, f = _table_index(t, uff.shape[0], 2.0 * step_time)
    return (1.0 - f) * uff[i0, 3] + f * uff[i1, 3], (1.0 - f) * uff[i0, 4] + f * uff[i1, 4]


@njit(cache=True, _nrt=False)
def walk(q, qd, clock, n, h, breaks, coefs, step_time, uff, gains, residual, touchdowns, ctrl_state,
         deck_x0, deck_dx, deck_phi, A_d, B_d, eta, etad, m, w, grf, u_mean, deck_y):
    """Advance the walker (and the bridge) by n substeps.

    Parameters
    ----------
    q, qd : (9,) arrays, updated in place
    clock : (1,) array
        Plan time, s, updated in place.
    n : int
    h : float
        Substep, s.
    breaks, coefs, step_time
        The gait plan (:meth:`GaitPlan.kernel_arrays`).
    uff : (n_tab, 5) array
        Feed-forward stride table (:func:`uff_eval`; columns 3, 4 the plan's torso pitch
        and rate, :func:`torso_ref_eval`).
    gains : (4, 6) array
        Rows of :data:`GAIN_ROWS`.
    residual : (6,) array
        Extra joint torque added before the limits (the RL action), N·m.
    touchdowns : (k,) array
        Stride phases in [0, 1) at which the right foot lands in the plan (the left
        lands half a stride later). Empty: no phase reset.
    ctrl_state : (CTRL_STATE_SIZE,) array
        Controller state, updated in place: [0:2] the time each foot has been unloaded
        (s, phase reset), [2:10] the contact force (x, y) on heel_r, toe_r, heel_l, toe_l
        of the last substep (N, balance terms). Zeros at the start of a walk.
    deck_x0, deck_dx, deck_phi, A_d, B_d
        The reduced bridge (:meth:`Bridge.kernel_data`); zero modes for rigid ground.
    eta, etad : (n_modes,) arrays
        Modal state, updated in place.
    m, w : BodyModel, Workspace
    grf : (4, 2) array, written
        Mean force of the surface on each contact point over the call, N.
    u_mean : (6,) array, written
        Mean joint torque over the call, N·m.
    deck_y : (2,) array, written
        Deck vertical displacement under each foot (midway between its heel and toe
        points) at the end, m.

    Returns
    -------
    int
        OK or the failing substep's status.
    """
    n_modes = eta.shape[0]
    total_mass = 0.0
    for b in range(m.mass.shape[0]):
        total_mass += m.mass[b]
    surface, force, ctrl, u = w.surface, w.force, w.ctrl, w.u
    psi, psid, psidd = w.plan[0], w.plan[1], w.plan[2]
    foot_timer = ctrl_state[0:2]
    for c in range(N_CONTACT):
        force[c, 0] = ctrl_state[2 + 2 * c]
        force[c, 1] = ctrl_state[3 + 2 * c]
    grf[:, :] = 0.0
    u_mean[:] = 0.0
    for i in range(n):
        t = clock[0]
        # 1. surface under each contact point (kinematics at the substep start); the
        #    deck element and shape values are kept for the point's load in step 3
        _contact_state(q, qd, m, w)
        for c in range(N_CONTACT):
            w.deck_e[c] = deck_point(w.cpos[c, 0], deck_x0, deck_dx, deck_phi, w.deck_n[c])
            uy, ux, vy, vx = deck_surface_at(w.deck_e[c], w.deck_n[c], eta, etad, deck_phi)
            surface[c, 0] = uy
            surface[c, 1] = vx
            surface[c, 2] = vy
        # 2. joint law (eq. 13) around the plan, then the body substep
        plan_eval(t, breaks, coefs, step_time, psi, psid, psidd)
        uff_eval(t, uff, step_time, u)
        for j in range(N_JOINTS):
            ctrl[0, j] = u[j] + residual[j]
            ctrl[1, j] = psi[j]
            ctrl[2, j] = psid[j]
            ctrl[3, j] = gains[0, j]
            ctrl[4, j] = gains[1, j]
            ctrl[5, j] = gains[2, j]
        com_vx = 0.0
        for b in range(m.mass.shape[0]):
            com_vx += m.mass[b] * w.vel[b, 0]
        phi_ref, phid_ref = torso_ref_eval(t, uff, step_time) if gains[3, 4] > 0.5 else (0.0, 0.0)
        _balance(q, qd, com_vx / total_mass, force, gains, ctrl, phi_ref, phid_ref)
        status = substep(q, qd, ctrl, h, surface, m, w, force, u, True)  # _contact_state did the kinematics
        if status != OK:
            return status
        # 3. the contact forces back onto the deck, and the bridge step
        if n_modes > 0:
            modal_step_reactions(eta, etad, A_d, B_d, deck_phi, w.deck_e, w.deck_n, force)
        clock[0] = t + h
        _phase_reset(force, m, h, step_time, touchdowns, foot_timer, clock)
        for c in range(N_CONTACT):
            grf[c, 0] += force[c, 0] / n
            grf[c, 1] += force[c, 1] / n
        for j in range(N_JOINTS):
            u_mean[j] += u[j] / n
    for c in range(N_CONTACT):
        ctrl_state[2 + 2 * c] = force[c, 0]
        ctrl_state[3 + 2 * c] = force[c, 1]
    _contact_state(q, qd, m, w)
    for foot in range(2):
        xa = 0.5 * (w.cpos[2 * foot, 0] + w.cpos[2 * foot + 1, 0])
        uy, ux, vy, vx = deck_surface(xa, eta, etad, deck_x0, deck_dx, deck_phi)
        deck_y[foot] = uy
    return OK


@njit(cache=True, _nrt=False)
def _balance(q, qd, com_vx, force, gains, ctrl, phi_ref, phid_ref):
    """The baseline's balance terms (SIMBICON-style; documented in control/baseline.py).

    - Stance hip: on a loaded leg the hip does not track its planned angle relative to the
      torso; it holds the torso upright in the world frame instead: by the leg's share s of
      the vertical load, the hip's joint PD is replaced by u = Kp_t φ2 + Kd_t φ̇2 (hip torque
      u acts −u on the torso), held over the substep (explicit, unlike the joint PD: stable
      while Kd_t h is small against the torso inertia, 3.4 kg m²).
    - Swing hip: the unloaded leg's hip target is held in the world frame (ψ_ref − φ2,
      rate ψ̇_ref − φ̇2) and moved by c_v (v_COM − v_plan) to place the foot.
    - Both hold the torso at (φ_ref, φ̇_ref) instead of upright: the plan's torso pitch
      under inverse dynamics with ``plan_torso``, else 0 (the world-frame thigh angle of
      the plan is ψ_ref + φ_ref).

    ``force`` is the contact force of the previous substep.
    """
    load_r = force[0, 1] + force[1, 1]
    load_l = force[2, 1] + force[3, 1]
    total = load_r + load_l
    for leg in range(2):
        j = 3 * leg
        load = load_r if leg == 0 else load_l
        share = load / total if total > 1.0 else 0.0
        if share < 0.0:
            share = 0.0
        # stance: hand the hip over to the torso-pitch law by the load share (the joint
        # row rebuilds its PD from the scaled gains)
        ctrl[0, j] += share * (gains[3, 0] * (q[2] - phi_ref) + gains[3, 1] * (qd[2] - phid_ref))
        ctrl[3, j] *= 1.0 - share
        ctrl[4, j] *= 1.0 - share
        # swing: world-frame target and foot placement
        w_swing = 1.0 - share
        ctrl[1, j] += w_swing * (phi_ref - q[2] + gains[3, 2] * (com_vx - gains[3, 3]))
        ctrl[2, j] += w_swing * (phid_ref - qd[2])  # the rate reference in the world frame too


#: foot load (fraction of body weight) above which a foot counts as down
LOAD_FRACTION = 0.05
#: a landing counts after at least this long unloaded, s (a swing, not a contact bounce)
MIN_SWING_TIME = 0.1
#: the plan clock is reset only if the landing is within this fraction of T of the plan
RESET_WINDOW = 0.3


@njit(cache=True, _nrt=False)
def _phase_reset(force, m, h, step_time, touchdowns, foot_timer, clock):
    """Event-based phase reset: when a swinging foot lands, the plan clock jumps to the
    planned touchdown time nearest to it (if within ``RESET_WINDOW`` T), so the plan
    follows the body rather than a stopwatch."""
    weight = 0.0
    for b in range(m.mass.shape[0]):
        weight += m.mass[b] * m.gravity
    period = 2.0 * step_time
    for foot in range(2):
        load = force[2 * foot, 1] + force[2 * foot + 1, 1]
        if load < LOAD_FRACTION * weight:
            foot_timer[foot] += h
            continue
        if foot_timer[foot] >= MIN_SWING_TIME and touchdowns.shape[0] > 0:
            best = 1e300
            for k in range(touchdowns.shape[0]):
                phase = touchdowns[k] + 0.5 * foot
                base = period * np.floor(clock[0] / period)
                for shift in (-1.0, 0.0, 1.0):
                    tp = base + period * (phase + shift)
                    if abs(tp - clock[0]) < abs(best - clock[0]):
                        best = tp
            if abs(best - clock[0]) < RESET_WINDOW * step_time:
                clock[0] = best
        foot_timer[foot] = 0.0


@njit(cache=True, _nrt=False)
def _contact_state(q, qd, m, w):
    """Body and contact-point kinematics at (q, qd) into ``w``."""
    _body_kinematics(q, qd, m, w)
    _contact_kinematics(m, w)

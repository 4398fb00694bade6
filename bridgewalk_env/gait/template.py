"""Initial supporting points from a kinematic template of observed gait.

Hand-picked joint angles rarely put both feet on the ground together in double support,
so the initial guess of the optimisation is built the way a gait lab reconstructs one:
from where the feet are, leg inverse kinematics gives the joint angles.

- The torso stays upright (φ2 = 0) and the hip moves forward at the walking speed a/T
  (on average: ``speed_swing`` varies it once per footstep).
- A foot in stance rolls over its heel after heel strike (heel rocker), lies flat, then
  rolls over its toe before toe-off (forefoot rocker), with the foot pitch angles of
  normal walking (≈ +10° at heel strike, ≈ −20° at toe-off; Perry, Winter).
- A swinging foot travels between footholds on a smooth path with a lift.
- The hip height is the highest the stance legs allow with their knees flexed by the
  stance-knee angle (≈ 10-15° in loading response and mid-stance, DATA.md); the other
  legs' knees follow from the inverse kinematics.

The gaits differ in their swing windows: "normal" swings each leg once per stride over
two step lengths; "legs-together" swings each leg twice per stride over one step length
(the leading foot steps a forward, the trailing foot is brought beside it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..human.body import HumanBody
from .library import check_gait
from .template_load import (LOAD_HARMONICS, PAD_ITERATIONS, centre_of_pressure, com_x_through_cop, held_bump,
                            held_smooth, people_bob, people_forces, periodic_derivative, smoothstep, sole_depth)

__all__ = ["GaitTemplate", "load_template", "template_angles", "template_plan"]


@dataclass(frozen=True)
class GaitTemplate:
    """Timing and foot motion of one leg over a stride (right leg; left = +½ stride).

    Attributes
    ----------
    swings : tuple of (start, end, advance)
        Swing windows in stride phase [0, 1] and how far the foot advances (in step lengths).
    heel_pitch, toe_pitch : float
        Foot pitch at heel strike (toes up, > 0) and at toe-off (heel up, < 0), rad.
    heel_rocker, toe_rocker : float
        Durations of the heel rocker (after heel strike) and of the forefoot rocker
        (heel-off to toe-off), stride phase.
    lift : float
        Peak lift of the swinging ankle above its stance height, m.
    stance_knee : float
        Knee flexion of the leg that sets the hip height, rad (> 0).
    hip_harmonics : int or None
        Harmonics per stride kept in the hip-height curve (None: ``HIP_HARMONICS_PER_SWING``
        per swing window).
    lift_peak : float
        Swing phase in (0, 1) at which the ankle lift peaks (0.5: mid-swing).
    smooth_descent : bool
        The swinging ankle's height goes from lift-off to landing height on a smoothstep
        (zero vertical speed at touchdown) instead of a straight line.
    bob_scale : float
        The smoothed hip-height curve's variation about its mean is scaled by this before
        it is lowered to reach (1: as smoothed; > 1 a larger vertical bob, straighter
        mid-stance knees).
    speed_swing : float
        Relative amplitude of the hip's forward-speed variation, once per footstep,
        slowest at ``slow_phase`` (0: constant speed a/T). A body vaulting over a stance
        leg slows as it rises and speeds up as it falls (inverted pendulum): over the
        long single support of a slow gait a constant speed is far from what gravity
        gives (a 2-cm rise needs 2 g h = 0.39 m²/s², more than the v² = 0.37 m²/s² of
        0.61 m/s).
    slow_phase : float
        Stride phase in [0, 1) at which the hip is slowest.
    hip_lead : float or None
        Hip x at phase 0 ahead of the right foothold, in step lengths (None: the gait's
        default, see :func:`_hip_offset`).
    pad_compression : bool
        Sink each stance foot into the ground by the depth its share of the body's load
        presses its contact springs (:func:`~.template_load.sole_depth`), so that the planned kinematics
        and the vertical forces agree: the load is M (g + ÿ) of the whole body's centre of
        mass on the template's own path (legs included, :data:`LOAD_HARMONICS` per stride),
        shared between the feet by a smoothstep over each double support
        (:func:`_stance_shares`). Without it the feet sit on the surface and, walked by
        inverse dynamics on a soft heel pad, the body finds its own sinking: the leg
        lengths differ by millimetres that decide each foot's load, and the body rings on
        its pads (≈ 5 Hz at 80 kN/m per foot).
    force_through_com : bool
        With ``pad_compression``: the hip's forward motion is not ``speed_swing``'s but the
        one for which the ground force points at the centre of mass (no moment about it,
        so an upright torso stays upright): ẍ = (F_y / M)(x − x_cop) / y + L̇ / (M y), the
        last term the moment the swinging legs' angular momentum L needs, on the periodic
        path that advances two step lengths per stride (:func:`~.template_load.com_x_through_cop`), with
        the centre of pressure of the feet's point loads at the template's depths. The
        inverted-pendulum speed change (slowest at mid-stance, braking then propulsion)
        comes out of it.
    share_hold : float
        With ``pad_compression``: the middle fraction of each double support over which the
        two feet carry half the load each (the smoothstep handover takes the rest; 0: the
        whole double support, in [0, 0.8]; a foot that only taps the ground carries ½ over
        the middle ``share_hold`` of its tap). A person bringing the feet together stands
        on both for a while.
    people_load : bool
        With ``pad_compression``, for a gait of one swing per stride: the body's vertical
        load is people's. Each foot carries the normative per-foot vertical force at the
        same fraction of its stance (:func:`~.template_load.people_forces`), their sum, scaled to a mean of
        one body weight, is M (g + ÿ) of the whole body's centre of mass: the COM's
        vertical path is its periodic double integral (:func:`~.template_load.people_bob`), placed as high
        as the stance legs reach (``hip_harmonics`` and ``bob_scale`` unused), and each
        foot's share of the load is its force over the sum (not a smoothstep).
    """

    swings: tuple[tuple[float, float, float], ...]
    heel_pitch: float
    toe_pitch: float
    heel_rocker: float
    toe_rocker: float
    lift: float
    stance_knee: float
    hip_harmonics: int | None = None
    lift_peak: float = 0.5
    smooth_descent: bool = False
    bob_scale: float = 1.0
    speed_swing: float = 0.0
    slow_phase: float = 0.0
    hip_lead: float | None = None
    pad_compression: bool = False
    force_through_com: bool = False
    share_hold: float = 0.0
    people_load: bool = False


def load_template(name: str, path=None) -> tuple[GaitTemplate, dict]:
    """The template and plan settings of a gait from ``configs/gait/<name>.yaml``.

    Returns
    -------
    template : GaitTemplate
    settings : dict with ``step_time`` (s), ``step_length`` (m), ``n_points`` (supporting
    points per joint per stride).
    """
    from ..config import default_config_path, from_mapping, load_yaml

    check_gait(name)
    raw = load_yaml(path or default_config_path("gait", f"{name.replace('-', '_')}.yaml"))
    cfg = from_mapping(_TemplateConfig, raw, f"gait.{name}")
    deg = np.radians
    tpl = GaitTemplate(tuple(tuple(w) for w in cfg.swings), deg(cfg.heel_pitch_deg), deg(cfg.toe_pitch_deg),
                       cfg.heel_rocker, cfg.toe_rocker, cfg.lift, deg(cfg.stance_knee_deg),
                       cfg.hip_harmonics, cfg.lift_peak, cfg.smooth_descent, cfg.bob_scale,
                       cfg.speed_swing, cfg.slow_phase, cfg.hip_lead, bool(cfg.pad_compression),
                       bool(cfg.force_through_com), float(cfg.share_hold), bool(cfg.people_load))
    return tpl, {"step_time": cfg.step_time, "step_length": cfg.step_length, "n_points": cfg.n_points}


#: harmonics per stride kept in the hip-height curve, per swing of one leg: the hip bobs
#: twice per swing window pair (normal gait: 4 per stride)
HIP_HARMONICS_PER_SWING = 4


@dataclass(frozen=True)
class _TemplateConfig:
    step_time: float
    step_length: float
    n_points: int
    swings: tuple[tuple[float, float, float], ...]
    heel_pitch_deg: float
    toe_pitch_deg: float
    heel_rocker: float
    toe_rocker: float
    lift: float
    stance_knee_deg: float
    hip_harmonics: int | None = None
    lift_peak: float = 0.5
    smooth_descent: bool = False
    bob_scale: float = 1.0
    speed_swing: float = 0.0
    slow_phase: float = 0.0
    hip_lead: float | None = None
    pad_compression: bool = False
    force_through_com: bool = False
    share_hold: float = 0.0
    people_load: bool = False

    def __post_init__(self) -> None:
        from ..config import check_positive, check_range

        check_positive("step_time", self.step_time)
        check_positive("step_length", self.step_length)
        if not 4 <= self.n_points <= 40:
            raise ValueError(f"n_points must lie in [4, 40], got {self.n_points}")
        for s0, s1, adv in self.swings:
            if not (0.0 <= s0 < s1 <= 1.0) or adv <= 0:
                raise ValueError(f"swings must be (start, end, advance) with 0 <= start < end <= 1, advance > 0; got {(s0, s1, adv)}")
        check_range("heel_pitch_deg", self.heel_pitch_deg, 0.0, 30.0)
        check_range("toe_pitch_deg", self.toe_pitch_deg, -80.0, 0.0)
        check_range("heel_rocker", self.heel_rocker, 0.0, 0.3)
        check_range("toe_rocker", self.toe_rocker, 0.0, 0.4)
        check_range("lift", self.lift, 0.0, 0.3)
        check_range("stance_knee_deg", self.stance_knee_deg, 0.0, 60.0)
        check_range("bob_scale", self.bob_scale, 0.0, 5.0)
        check_range("speed_swing", self.speed_swing, 0.0, 0.9)
        check_range("slow_phase", self.slow_phase, 0.0, 1.0, high_open=True)
        check_range("lift_peak", self.lift_peak, 0.0, 1.0, low_open=True, high_open=True)
        if self.hip_lead is not None:
            check_range("hip_lead", self.hip_lead, -1.0, 1.0)
        check_range("share_hold", self.share_hold, 0.0, 0.8)
        if self.people_load and not self.pad_compression:
            raise ValueError("people_load needs pad_compression: true (the feet carry people's loads)")
        if self.people_load and len(self.swings) != 1:
            raise ValueError(f"people_load needs one swing per stride (normal walking: people's per-foot force is "
                             f"over one stance), got {len(self.swings)} swings")
        if self.force_through_com and not self.pad_compression:
            raise ValueError("force_through_com needs pad_compression: true (it uses the feet's loads)")
        if self.hip_harmonics is not None and not 1 <= self.hip_harmonics <= 40:
            raise ValueError(f"hip_harmonics must lie in [1, 40], got {self.hip_harmonics}")


def _foot_path(tpl: GaitTemplate, tau: np.ndarray, body: HumanBody, a: float):
    """Ankle position (n, 2) and foot pitch (n,) of the right foot over the stride phases tau."""
    cfg = body.config
    heel = np.array(cfg.heel)
    toe = np.array(cfg.toe)
    per_stride = sum(adv for (_, _, adv) in tpl.swings) * a
    # foothold (ankle x when flat) at tau: advances of the strides and swings completed
    ankle = np.zeros((len(tau), 2))
    pitch = np.zeros(len(tau))
    for i, t_abs in enumerate(tau):
        t = t_abs % 1.0
        x0 = np.floor(t_abs) * per_stride
        state = None
        for (s0, s1, adv) in tpl.swings:
            if t >= s1:
                x0 += adv * a
            elif t > s0:
                state = (s0, s1, adv, x0)
        if state is not None:  # swinging from x0 to x0 + adv·a
            s0, s1, adv, x0 = state
            u = (t - s0) / (s1 - s0)
            toe_pitch = tpl.toe_pitch * _rocker_scale(tpl, _since_landing(tpl, s0))  # the stance before
            p_start = _rocker_ankle(toe, toe_pitch, x0, cfg.ankle_height)
            p_end = _rocker_ankle(heel, tpl.heel_pitch, x0 + adv * a, cfg.ankle_height)
            ankle[i, 0] = p_start[0] + (p_end[0] - p_start[0]) * smoothstep(u)
            descent = smoothstep(u) if tpl.smooth_descent else u
            # lift: sin² bump with its peak moved to lift_peak (u ** p = ½ there)
            bump = np.sin(np.pi * u ** (np.log(0.5) / np.log(tpl.lift_peak))) ** 2
            ankle[i, 1] = p_start[1] + (p_end[1] - p_start[1]) * descent + tpl.lift * bump
            pitch[i] = toe_pitch + (tpl.heel_pitch - toe_pitch) * smoothstep(u)
            continue
        # stance: time since the last landing and until the next lift-off
        since = _since_landing(tpl, t)
        until = min(((s0 - t) % 1.0) for (s0, s1, _) in tpl.swings)
        k = _rocker_scale(tpl, since + until)  # a foot that only taps the ground rolls less
        if since < k * tpl.heel_rocker:  # heel rocker: pitch heel_pitch -> 0 about the heel
            th = tpl.heel_pitch * (1.0 - smoothstep(since / (k * tpl.heel_rocker)))
            ankle[i] = _rocker_ankle(heel, th, x0, cfg.ankle_height)
            pitch[i] = th
        elif until < k * tpl.toe_rocker:  # forefoot rocker: 0 -> toe_pitch about the toe
            th = k * tpl.toe_pitch * (1.0 - smoothstep(until / (k * tpl.toe_rocker)))
            ankle[i] = _rocker_ankle(toe, th, x0, cfg.ankle_height)
            pitch[i] = th
        else:
            ankle[i] = (x0, cfg.ankle_height)
    return ankle, pitch


def _since_landing(tpl: GaitTemplate, t: float) -> float:
    """Stride phase since the foot last landed, at phase t (at a swing start: the stance
    before that swing)."""
    return min(((t - s1) % 1.0) for (_, s1, _) in tpl.swings)


def _rocker_scale(tpl: GaitTemplate, stance: float) -> float:
    """Heel and forefoot rockers (durations and toe-off pitch) scaled down for a stance
    shorter than both together: a foot that only taps the ground between two swings (the
    joining foot of the legs-together gait, which leads next) cannot roll over heel and
    toe, and a full toe-off pitch right after its landing would be a jump in the foot's
    attitude."""
    return min(1.0, stance / (tpl.heel_rocker + tpl.toe_rocker))


def _rocker_ankle(point, pitch, x_flat, ankle_height):
    """Ankle position when the foot, pitched by ``pitch``, pivots on ``point`` (ankle frame)
    held where it lies when the foot is flat with the ankle at x_flat."""
    pivot = np.array([x_flat + point[0], 0.0])
    c, s = np.cos(pitch), np.sin(pitch)
    return pivot - np.array([c * point[0] - s * point[1], s * point[0] + c * point[1]])


def _leg_ik(hip, ankle, l1, l2):
    """Thigh and shank absolute angles (CCW from hanging) reaching ankle from hip, knee forward."""
    d = ankle - hip
    dist = np.minimum(np.hypot(d[:, 0], d[:, 1]), (l1 + l2) * (1 - 1e-9))
    alpha = np.arctan2(d[:, 0], -d[:, 1])
    beta = np.arccos(np.clip((l1**2 + dist**2 - l2**2) / (2 * l1 * dist), -1, 1))
    gamma = np.arccos(np.clip((l2**2 + dist**2 - l1**2) / (2 * l2 * dist), -1, 1))
    return alpha + beta, alpha - gamma


def template_angles(tpl: GaitTemplate, body: HumanBody, step_length: float, n: int = 400,
                    step_time: float | None = None):
    """Joint angles of the template over one stride (in stride phase: the step time only
    scales the clock; it is needed only with ``tpl.pad_compression``, for the load).

    Returns
    -------
    tau : (n,) stride phases; psi_right : (n, 3) hip, knee, ankle of the right leg, rad;
    hip : (n, 2) hip position (right leg's frame of the stride, x from the first foothold), m.
    """
    cfg = body.config
    l1, l2 = cfg.length("thigh"), cfg.length("shank")
    tau = np.arange(n) / n
    a = step_length
    feet = [_foot_path(tpl, tau, body, a), _foot_path(tpl, tau + 0.5, body, a)]
    # the left foot's footholds are half a stride later: shift them back by the advance
    # per half stride (one step length) so both legs share one ground frame
    feet[1][0][:, 0] -= a
    in_stance = [_in_stance(tpl, tau + sh) for sh in (0.0, 0.5)]
    x_hip = _hip_x(tpl, tau, a)
    reach = np.sqrt(l1**2 + l2**2 + 2 * l1 * l2 * np.cos(tpl.stance_knee))
    if tpl.pad_compression and step_time is None:  # (people_load needs pad_compression)
        raise ValueError("template_angles needs step_time with pad_compression (the load is M (g + ÿ_COM))")
    bob = None
    if tpl.people_load:  # the COM's path whose load is people's (the hip's, until the COM is known)
        feet_loads = people_forces(tpl, tau)  # (n, 2) body weights
        bob = people_bob(feet_loads.sum(1), body.gravity, 2.0 * step_time)
    y_hip = _hip_height(tpl, [f[0] for f in feet], in_stance, x_hip, reach, bob)
    if tpl.pad_compression:
        if tpl.people_load:
            shares = feet_loads / feet_loads.sum(1, keepdims=True)
        else:
            shares = _stance_shares(tpl, tau)
        length = cfg.toe[0] - cfg.heel[0]
        ankles = [f[0] for f in feet]
        passes = PAD_ITERATIONS * (2 if tpl.force_through_com else 1)
        for _ in range(passes):  # the depths (and the forward path) move the hip curve a little: repeat
            com = _centre_of_mass(body, np.column_stack([x_hip, y_hip]), ankles, [f[1] for f in feet])
            # the swinging leg's IK is not band-limited: the load's harmonics only
            ydd = periodic_derivative(com[:, 1], 2.0 * step_time, 2, LOAD_HARMONICS)
            load = body.total_mass * (body.gravity + ydd)  # (n,) N, the body's vertical load
            depths = [sole_depth(shares[:, f] * load, pitch, cfg.contact.stiffness, length)
                      for f, (_, pitch) in enumerate(feet)]
            lowered = [ankle - np.column_stack([np.zeros(n), d]) for (ankle, _), d in zip(feet, depths)]
            if tpl.force_through_com:
                cop = centre_of_pressure(cfg, lowered, [f[1] for f in feet], cfg.contact.stiffness)
                spin = _angular_momentum(body, np.column_stack([x_hip, y_hip]), lowered, [f[1] for f in feet],
                                         2.0 * a, 2.0 * step_time)
                spin_rate = periodic_derivative(spin, 2.0 * step_time, 1, LOAD_HARMONICS)  # dL/dt, N m
                x_com = com_x_through_cop(load / body.total_mass, cop, com[:, 1], 2.0 * a, 2.0 * step_time,
                                           spin_rate / (body.total_mass * com[:, 1]))
                x_hip = x_com - (com[:, 0] - x_hip)
            # people_load: the whole body's COM (not the hip) on people's path
            com_bob = None if bob is None else bob - (com[:, 1] - y_hip)
            y_hip = _hip_height(tpl, lowered, in_stance, x_hip, reach, com_bob)
            ankles = lowered
        feet = [(lowered[f], feet[f][1]) for f in (0, 1)]
    hip = np.column_stack([x_hip, y_hip])
    return tau, _leg_angles(hip, *feet[0], l1, l2), hip


def _leg_angles(hip: np.ndarray, ankle: np.ndarray, pitch: np.ndarray, l1: float, l2: float) -> np.ndarray:
    """(n, 3) hip, knee and ankle angles of a leg (torso upright) reaching ``ankle`` (n, 2)
    from ``hip`` (n, 2) with its foot pitched by ``pitch`` (n,)."""
    th, sh = _leg_ik(hip, ankle, l1, l2)
    return np.column_stack([th, sh - th, pitch - sh])


def _pose(body: HumanBody, hip: np.ndarray, ankles, pitches) -> np.ndarray:
    """(n, 9) generalised coordinates of the template's poses: the torso upright with its
    hip at ``hip``, each leg reaching its ankle with its foot's pitch."""
    cfg = body.config
    l1, l2 = cfg.length("thigh"), cfg.length("shank")
    q = np.zeros((len(hip), 9))
    q[:, 0] = hip[:, 0]
    q[:, 1] = hip[:, 1] + cfg.segments.torso.com_fraction * cfg.length("torso")  # torso COM above the hip
    for leg, (ankle, pitch) in enumerate(zip(ankles, pitches)):
        q[:, 3 + 3 * leg:6 + 3 * leg] = _leg_angles(hip, ankle, pitch, l1, l2)
    return q


def _centre_of_mass(body: HumanBody, hip: np.ndarray, ankles, pitches) -> np.ndarray:
    """(n, 2) the whole body's centre of mass in the template's poses (:func:`_pose`; the
    swinging leg's mass moves it about a centimetre against the hip)."""
    return np.array([body.center_of_mass(qi)[0] for qi in _pose(body, hip, ankles, pitches)])


def _angular_momentum(body: HumanBody, hip: np.ndarray, ankles, pitches, advance: float,
                      period: float) -> np.ndarray:
    """(n,) angular momentum of the whole body about its centre of mass, N m s, over the
    template's stride (torso upright, legs reaching their ankles; velocities by periodic
    central differences, the forward position unwrapped by ``advance`` per ``period``)."""
    n = len(hip)
    q = _pose(body, hip, ankles, pitches)
    after, before = np.roll(q, -1, axis=0), np.roll(q, 1, axis=0)
    after[-1, 0] += advance
    before[0, 0] -= advance
    qd = (after - before) / (2.0 * period / n)
    m, inertia = body.tree.mass, body.tree.inertia
    spin = np.empty(n)
    for i in range(n):
        w = body._kin(q[i], qd[i])
        r = w["pos"] - m @ w["pos"] / m.sum()
        v = w["vel"] - m @ w["vel"] / m.sum()
        spin[i] = float(inertia @ w["phid"] + m @ (r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0]))
    return spin


def _hip_height(tpl: GaitTemplate, ankles, in_stance, x_hip, reach, bob=None):
    """The hip height (n,) over the stride: the highest the stance legs reach (knees flexed
    by the stance-knee angle), smoothed to its low harmonics, its bob scaled, then lowered
    until every stance leg reaches. ``bob`` (n,) m, if given, is the curve's shape instead
    (``people_load``): only its level is set, as high as the stance legs reach."""
    y_hip = np.full(len(x_hip), np.inf)
    for ankle, st in zip(ankles, in_stance):
        dx = x_hip - ankle[:, 0]
        y = ankle[:, 1] + np.sqrt(np.maximum(reach**2 - dx**2, 1e-6))
        y_hip = np.where(st, np.minimum(y_hip, y), y_hip)
    if bob is not None:
        return bob - float(np.max(bob - y_hip))
    # the stance legs' limit switches between legs when a foot lands: keep the low
    # harmonics (two per footstep) and lower the curve until every stance leg reaches
    spec = np.fft.rfft(y_hip)
    keep = tpl.hip_harmonics if tpl.hip_harmonics is not None else HIP_HARMONICS_PER_SWING * len(tpl.swings)
    spec[keep + 1:] = 0.0
    smooth = np.fft.irfft(spec, len(x_hip))
    smooth = smooth.mean() + tpl.bob_scale * (smooth - smooth.mean())
    return smooth - max(0.0, float(np.max(smooth - y_hip)))


def _in_stance(tpl: GaitTemplate, tau: np.ndarray) -> np.ndarray:
    """(n,) bool: the right foot is down at stride phases tau (outside every swing window)."""
    return np.array([not any(s0 < t < s1 for (s0, s1, _) in tpl.swings) for t in np.mod(tau, 1.0)])


def _stance_shares(tpl: GaitTemplate, tau: np.ndarray) -> np.ndarray:
    """(n, 2) share of the body's vertical load on the right and the left foot over the
    stride phases tau: 1 on a foot alone in stance, 0 in swing, and over each double
    support a smoothstep from the trailing foot to the leading one (the foot that landed
    last), from its landing to the trailing foot's lift-off (held at ½ over the middle
    ``share_hold`` of it); a foot that only taps the ground (it lifts again before the other
    foot does: the joining foot of the legs-together gait) carries ½ sin²(π u) over its tap
    (with ``share_hold``: ½ over the middle ``share_hold`` of the tap, smoothsteps either side)."""
    n = len(tau)
    stance = np.zeros((n, 2), dtype=bool)
    since, until = np.zeros((n, 2)), np.zeros((n, 2))
    for f, shift in enumerate((0.0, 0.5)):
        stance[:, f] = _in_stance(tpl, tau + shift)
        for i, t in enumerate(np.mod(tau + shift, 1.0)):
            since[i, f] = _since_landing(tpl, t)
            until[i, f] = min(((s0 - t) % 1.0) for (s0, _, _) in tpl.swings)
    share = stance.astype(float)
    for i in np.flatnonzero(stance[:, 0] & stance[:, 1]):
        lead = int(since[i, 1] < since[i, 0])
        if until[i, 1 - lead] <= until[i, lead]:  # a handover: the trailing foot lifts first
            span = since[i, lead] + until[i, 1 - lead]
            share[i, lead] = held_smooth(since[i, lead] / span, tpl.share_hold) if span > 0 else 0.5
        else:  # a tap: the foot that landed lifts again first, its load rises and falls
            span = since[i, lead] + until[i, lead]
            share[i, lead] = 0.5 * held_bump(since[i, lead] / span, tpl.share_hold) if span > 0 else 0.0
        share[i, 1 - lead] = 1.0 - share[i, lead]
    return share


def _hip_x(tpl: GaitTemplate, tau: np.ndarray, a: float) -> np.ndarray:
    """Hip x over the stride phases tau (m, right leg's frame): mean speed a/T, its
    variation ``speed_swing`` once per footstep, slowest at ``slow_phase``.

    The integral of :func:`_hip_speed` over the stride phase (dt = 2T dτ):
    x = 2a τ − (s a / 2π) sin(4π(τ − τ_slow)) + x0; the offset keeps x at τ = 0 where
    :func:`_hip_offset` puts it.
    """
    wave = lambda t: np.sin(4 * np.pi * (t - tpl.slow_phase))  # noqa: E731
    return 2 * a * tau - tpl.speed_swing * a / (2 * np.pi) * (wave(tau) - wave(0.0)) + _hip_offset(tpl, a)


def _hip_speed(tpl: GaitTemplate, tau, a: float, step_time: float):
    """Hip forward speed at stride phases tau, m/s: ẋ = (a/T)(1 − s cos(4π(τ − τ_slow)))."""
    return a / step_time * (1.0 - tpl.speed_swing * np.cos(4 * np.pi * (np.asarray(tau) - tpl.slow_phase)))


def _hip_offset(tpl: GaitTemplate, a: float) -> float:
    """Hip x at phase 0 relative to the right foothold.

    Normal gait: the right heel strikes a ahead of the left foot, the hip about midway.
    Legs-together: the feet are together under the hip. ``hip_lead`` overrides both.
    """
    if tpl.hip_lead is not None:
        return tpl.hip_lead * a
    return -0.5 * a if len(tpl.swings) == 1 else 0.0


def fit_supporting_points(tau, psi, n_points: int, period: float) -> np.ndarray:
    """Least-squares supporting points of a periodic cubic spline through (tau, psi).

    The periodic spline is linear in its knot values, so the best knot values for dense
    samples are a linear least-squares problem (better than interpolating the samples).

    Parameters
    ----------
    tau : (n,) stride phases in [0, 1); psi : (n, 3) samples
    n_points : int, equally spaced knots; period : float, s

    Returns
    -------
    (n_points, 3) knot values
    """
    from scipy.interpolate import CubicSpline

    knots = np.append(np.arange(n_points) / n_points, 1.0) * period
    basis = np.empty((len(tau), n_points))
    for k in range(n_points):
        y = np.zeros(n_points + 1)
        y[k] = 1.0
        if k == 0:
            y[-1] = 1.0
        basis[:, k] = CubicSpline(knots, y, bc_type="periodic")(tau * period)
    return np.linalg.lstsq(basis, psi, rcond=None)[0]


def template_plan(name: str, body: HumanBody, path=None):
    """The initial :class:`~bridgewalk_env.gait.spline.GaitPlan` of a gait: supporting points
    least-squares fitted to the template at ``n_points`` equally spaced stride phases, and
    the template's torso state at t = 0."""
    from .spline import GaitPlan

    tpl, st = load_template(name, path)
    n_fine = 40 * st["n_points"]
    tau, psi, hip = template_angles(tpl, body, st["step_length"], n_fine, st["step_time"])
    stride = 2 * st["step_time"]
    points = fit_supporting_points(tau, psi, st["n_points"], stride)
    phases = np.arange(st["n_points"]) / st["n_points"]
    com_above_hip = body.config.segments.torso.com_fraction * body.config.length("torso")
    dy = (hip[1, 1] - hip[-1, 1]) / (2 * stride / n_fine)  # periodic central difference
    if tpl.force_through_com:  # the hip path's own speed at phase 0 (periodic up to 2 a)
        dx = (hip[1, 0] - hip[-1, 0] + 2 * st["step_length"]) / (2 * stride / n_fine)
    else:
        dx = float(_hip_speed(tpl, 0.0, st["step_length"], st["step_time"]))
    torso = np.array([hip[0, 1] + com_above_hip, 0.0, dx, dy, 0.0])
    touchdowns = tuple(float(s1 % 1.0) for (_, s1, _) in tpl.swings)
    return GaitPlan(name, st["step_time"], phases, points, torso, st["step_length"], touchdowns,
                    {"template": tpl, "x_hip0": float(hip[0, 0])})

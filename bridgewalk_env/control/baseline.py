"""The baseline controller: the paper's eq. 13 plus two documented balance terms.

Per joint, around the planned gait (ψ_des, ψ̇_des from the splines of eq. 11):

    u = u_ff(phase) + Kp (ψ_des − ψ) + Kd (ψ̇_des − ψ̇)            (eq. 13, stabilising sign)

with u_ff the inverse-dynamics torque of the plan (:mod:`bridgewalk_env.gait`). Eq. 13
alone walks a few steps and then loses the torso (it controls joint angles, not the
body's attitude), so the baseline adds, as the issue allows and SIMBICON (Yin, Loken &
van de Panne 2007) does:

- **stance hip holds the torso**: on a loaded leg, by its share s of the vertical load,
  the hip's joint PD is handed over to u = K_t φ2 + D_t φ̇2, which holds the torso
  upright in the world frame (hip torque u acts −u on the torso);
- **swing hip in the world frame, with foot placement**: the unloaded leg's hip target
  is ψ_des − φ2 (a world-frame thigh angle) moved by c_v (v_COM − v_plan);
- **phase reset**: when a swinging foot lands, the plan clock jumps to the planned
  touchdown nearest to it (within 0.3 T), so the plan follows the body;
- **plan torso** (``BalanceGains.plan_torso``, legs-together): both hip rules hold the
  torso at the plan's pitch and pitch rate under inverse dynamics (a stride table
  beside u_ff) instead of upright, so the swing thigh keeps its planned world angle
  ψ_des + φ2,plan. Off for the normal gait (its plan rocks ±1.9°; its gains and the
  results built on them were made upright);
- **double support by roles** (``BalanceGains.double_support_lead`` θ, 0 = off, the
  shipped gaits): in double support the leading leg takes the torso law once it carries θ
  of the load and the trailing leg pushes off on its own PD and plan. With load shares
  (θ = 0) a gait with 20 % double support hands the trailing hip half over to the torso
  during push-off; that law was made for a gait with ≈ 2 % (walker-load work, docs/gait.md).

The loads used are the last substep's contact forces, carried between calls with the
phase-reset timers (``ctrl_state`` of :func:`bridgewalk_env.sim.walk.walk`), so the
control step never changes the physics (tested bit for bit). The total torque is clipped at human joint-torque limits. The law runs inside the
compiled loop (:mod:`bridgewalk_env.sim.walk`), evaluated at every physics substep and
applied implicitly in velocity (the joint PD is stable for any gain at the 1 ms step; the
torso term is explicit, fine while Kd_t·h is small against the torso's inertia).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..config import check_nonnegative, check_positive, check_range, default_config_path, from_mapping, load_yaml
from ..human.similarity import Similarity
from ..io import read_json

__all__ = ["JointGains", "BalanceGains", "BaselineGains", "load_baseline_gains", "load_tuned_gains", "interpolate_gains",
           "FEEDFORWARD_DOUBLE_SUPPORT"]


@dataclass(frozen=True)
class JointGains:
    """One value per joint type; both legs use the same (one description, mirrored)."""

    hip: float
    knee: float
    ankle: float

    def __post_init__(self) -> None:
        for name in ("hip", "knee", "ankle"):
            check_nonnegative(name, getattr(self, name))

    def per_joint(self) -> np.ndarray:
        """(6,) in the joint order hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l."""
        return np.array([self.hip, self.knee, self.ankle] * 2)


@dataclass(frozen=True)
class BalanceGains:
    torso_kp: float
    torso_kd: float
    swing_velocity_gain: float
    plan_torso: bool = False
    """Hold the torso at the plan's pitch under inverse dynamics instead of upright."""
    double_support_lead: float = 0.0
    """θ in [0, 1]: in double support the leading leg takes the torso law once it carries θ
    of the load, the trailing leg pushes off tracking its plan (0: both by their load
    shares, the law of a gait with little double support; :func:`bridgewalk_env.control.law.balance`)."""

    def __post_init__(self) -> None:
        check_nonnegative("torso_kp", self.torso_kp)
        check_nonnegative("torso_kd", self.torso_kd)
        check_nonnegative("swing_velocity_gain", self.swing_velocity_gain)
        check_range("double_support_lead", self.double_support_lead, 0.0, 1.0)
        if not isinstance(self.plan_torso, (bool, np.bool_)):
            raise ValueError(f"plan_torso must be true or false, got {self.plan_torso!r}")


#: how the feed-forward may share the feet's forces in double support (BaselineGains)
FEEDFORWARD_DOUBLE_SUPPORT = ("pads", "load")


@dataclass(frozen=True)
class BaselineGains:
    """Gains and limits of the baseline for one gait."""

    kp: JointGains
    kd: JointGains
    torque_limit: JointGains
    balance: BalanceGains
    feedforward_from: int = 0
    """Which inverse-dynamics footsteps the feed-forward stride table
    (:func:`bridgewalk_env.sim.simulator.feedforward_table`) is taken from. 0: the first
    footstep, mirrored for the second: it carries the start's transient, so it jumps where
    its halves meet (the shipped normal plan: 53 N m at the hip) and the phase reset at each
    landing near a junction replays the jump. k in 1..6: the right leg over the stride of
    footsteps k + 1 and k + 2, past the transient (the shipped gains: normal 3, legs-together
    2; docs/gait.md "Baseline controller")."""
    feedforward_double_support: str = "pads"
    """How the feed-forward's inverse dynamics shares the feet's forces in double support:
    ``pads`` as the pads push (the feet's internal squeeze and the opposed hip torques it
    needs included; the shipped gains), ``load`` the horizontal force shared by vertical load,
    no squeeze (:func:`bridgewalk_env.gait.inverse_dynamics.without_squeeze`: smooth hip
    torques; docs/gait.md "Status")."""

    def __post_init__(self) -> None:
        if self.feedforward_double_support not in FEEDFORWARD_DOUBLE_SUPPORT:
            raise ValueError(f"feedforward_double_support must be one of {', '.join(FEEDFORWARD_DOUBLE_SUPPORT)}, "
                             f"got {self.feedforward_double_support!r}")
        for name in ("hip", "knee", "ankle"):
            check_positive(f"torque_limit.{name}", getattr(self.torque_limit, name))
        if self.feedforward_from not in range(7):
            raise ValueError(f"feedforward_from must be an integer in [0, 6] (footsteps skipped), got {self.feedforward_from!r}")

    def scaled(self, similarity: Similarity) -> "BaselineGains":
        """The gains of a dynamically similar walker (:class:`~bridgewalk_env.human.similarity.Similarity`):
        Kp, torque limits and K_t ·μλ (N·m/rad), Kd and D_t ·μλ√λ (N·m·s/rad), the swing
        foot-placement gain c_v /√λ (rad per m/s); the rest are dimensionless."""
        if similarity.identity:
            return self

        def joints(j: JointGains, factor: float) -> JointGains:
            return JointGains(j.hip * factor, j.knee * factor, j.ankle * factor)

        s, b = similarity, self.balance
        balance = replace(b, torso_kp=b.torso_kp * s.torque, torso_kd=b.torso_kd * s.rotational_damping,
                          swing_velocity_gain=b.swing_velocity_gain / s.velocity)
        return replace(self, kp=joints(self.kp, s.torque), kd=joints(self.kd, s.rotational_damping),
                       torque_limit=joints(self.torque_limit, s.torque), balance=balance)

    def kernel_array(self, speed: float) -> np.ndarray:
        """The (4, 6) ``gains`` array of :func:`bridgewalk_env.sim.walk.walk`."""
        g = np.zeros((4, 6))
        g[0] = self.kp.per_joint()
        g[1] = self.kd.per_joint()
        g[2] = self.torque_limit.per_joint()
        g[3, :6] = [self.balance.torso_kp, self.balance.torso_kd, self.balance.swing_velocity_gain, speed,
                    1.0 if self.balance.plan_torso else 0.0, self.balance.double_support_lead]
        return g


def interpolate_gains(gains: list[BaselineGains], weights: list[float]) -> BaselineGains:
    """Σ w_i gains_i of the gains of one body's family anchors (:mod:`bridgewalk_env.gait.family`):
    every gain and limit linearly; the switches (``plan_torso``, ``feedforward_from``,
    ``feedforward_double_support``) must agree. One set with weight 1 is returned itself.

    Raises
    ------
    ValueError
        Different lengths, or anchors whose switches differ (named).
    """
    if len(gains) != len(weights) or not gains:
        raise ValueError(f"gains and weights must be non-empty and of equal length, got {len(gains)} and {len(weights)}")
    if len(gains) == 1 and weights[0] == 1.0:
        return gains[0]
    first = gains[0]
    for g in gains[1:]:
        for name, a, b in (("balance.plan_torso", first.balance.plan_torso, g.balance.plan_torso),
                           ("feedforward_from", first.feedforward_from, g.feedforward_from),
                           ("feedforward_double_support", first.feedforward_double_support,
                            g.feedforward_double_support)):
            if a != b:
                raise ValueError(f"family anchors' gains differ in {name} ({a!r} and {b!r}); they cannot be interpolated")

    def mix(get):
        return float(sum(w * get(g) for w, g in zip(weights, gains)))

    def joints(field: str) -> JointGains:
        return JointGains(*(mix(lambda g, j=j: getattr(getattr(g, field), j)) for j in ("hip", "knee", "ankle")))

    balance = replace(first.balance, **{k: mix(lambda g, k=k: getattr(g.balance, k))
                                        for k in ("torso_kp", "torso_kd", "swing_velocity_gain", "double_support_lead")})
    return replace(first, kp=joints("kp"), kd=joints("kd"), torque_limit=joints("torque_limit"), balance=balance)


def load_baseline_gains(gait: str, path: str | Path | None = None) -> BaselineGains:
    """The baseline gains of ``gait`` from ``configs/control/baseline.yaml`` (or ``path``)."""
    raw = load_yaml(path or default_config_path("control", "baseline.yaml"))
    key = gait.replace("-", "_")
    if key not in raw:
        raise ValueError(f"no baseline gains for gait {gait!r}; the file has {', '.join(raw)}")
    return from_mapping(BaselineGains, raw[key], f"baseline.{key}")


def load_tuned_gains(path: str | Path) -> BaselineGains:
    """The gains of a gains tuner's record (``bridgewalk gait tune --out``: its ``gains_full``)."""
    record = read_json(path, "gains record")
    if "gains_full" not in record:
        raise ValueError(f"{path}: not a gains tuner's record (no 'gains_full')")
    return from_mapping(BaselineGains, record["gains_full"], "gains")

"""Anthropometry of the planar human: segment masses, lengths, COMs and inertias.

Numbers come from Winter's table (Dempster data) as fractions of body mass and
height; ``configs/human/default.yaml`` holds them with their sources. Derived values
(segment mass, COM position, moment of inertia) are properties, never stored copies.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..config import check_positive, check_range, load_config

__all__ = ["SegmentFractions", "Segments", "FootGeometry", "ContactParameters", "JointLimits", "HumanConfig"]


@dataclass(frozen=True)
class SegmentFractions:
    """One segment as fractions of body mass (``mass_fraction``) and height (``length_fraction``).

    ``com_fraction`` and ``gyration_fraction`` are fractions of the segment length:
    COM distance from the proximal end and radius of gyration about the COM.
    """

    mass_fraction: float
    com_fraction: float
    gyration_fraction: float
    length_fraction: float

    def __post_init__(self) -> None:
        check_range("mass_fraction", self.mass_fraction, 0.0, 1.0, low_open=True)
        check_range("com_fraction", self.com_fraction, 0.0, 1.0)
        check_range("gyration_fraction", self.gyration_fraction, 0.0, 1.0, low_open=True)
        check_range("length_fraction", self.length_fraction, 0.0, 1.0, low_open=True)


@dataclass(frozen=True)
class Segments:
    """The four segment types; both legs are built from the same thigh, shank and foot."""

    torso: SegmentFractions
    thigh: SegmentFractions
    shank: SegmentFractions
    foot: SegmentFractions

    def __post_init__(self) -> None:
        total = self.torso.mass_fraction + 2 * (
            self.thigh.mass_fraction + self.shank.mass_fraction + self.foot.mass_fraction
        )
        if abs(total - 1.0) > 1e-3:
            raise ValueError(f"segments: mass fractions must sum to 1 (torso + 2 legs), got {total:.4f}")


@dataclass(frozen=True)
class FootGeometry:
    """Foot contact geometry relative to the ankle joint, fractions of height."""

    ankle_height_fraction: float
    heel_fraction: float
    toe_fraction: float

    def __post_init__(self) -> None:
        for name in ("ankle_height_fraction", "heel_fraction", "toe_fraction"):
            check_range(name, getattr(self, name), 0.0, 0.5, low_open=True)


#: largest Hunt–Crossley coefficient accepted, s/m (gait2d uses 0.85; 10 damps a 1-cm
#: penetration's spring force at 0.1 m/s as much again)
HUNT_CROSSLEY_MAX = 10.0


@dataclass(frozen=True)
class ContactParameters:
    """Foot-ground contact per contact point (paper eqs. 4-6).

    Attributes
    ----------
    stiffness : float
        k of eq. 4, N/m (> 0).
    damping : float
        b of eq. 4, N·s/m (>= 0).
    friction : float
        Coulomb coefficient mu of eq. 5 (>= 0).
    slip_velocity : float
        v0, m/s (> 0): below it the linear law of eq. 6 holds with gain g = 1/v0,
        which makes the friction force continuous at the switch.
    hunt_crossley : float
        c_hc, s/m, in [0, 10]: a Hunt–Crossley damping c_hc × spring force on top of
        ``damping`` (:mod:`bridgewalk_env.dynamics.contact`); 0 is the paper's linear law.
    """

    stiffness: float
    damping: float
    friction: float
    slip_velocity: float
    hunt_crossley: float = 0.0

    def __post_init__(self) -> None:
        check_positive("contact.stiffness", self.stiffness)
        check_range("contact.damping", self.damping, 0.0, float("inf"))
        check_range("contact.friction", self.friction, 0.0, float("inf"))
        check_positive("contact.slip_velocity", self.slip_velocity)
        check_range("contact.hunt_crossley", self.hunt_crossley, 0.0, HUNT_CROSSLEY_MAX)

    @property
    def gain(self) -> float:
        """The gain g of eq. 6, s/m: g = 1/v0."""
        return 1.0 / self.slip_velocity


@dataclass(frozen=True)
class JointLimits:
    """Sagittal range of motion per joint type, (min, max) degrees in the model's signs."""

    hip: tuple[float, float]
    knee: tuple[float, float]
    ankle: tuple[float, float]

    def __post_init__(self) -> None:
        for name in ("hip", "knee", "ankle"):
            lo, hi = getattr(self, name)
            if not (-180.0 <= lo < hi <= 180.0):
                raise ValueError(f"joint_limits_deg.{name} must be (min, max) with -180 <= min < max <= 180, got {(lo, hi)}")

    def radians(self) -> tuple[tuple[float, float], ...]:
        """((min, max) rad) for hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l."""
        per = [tuple(float(v) * 3.141592653589793 / 180.0 for v in getattr(self, n)) for n in ("hip", "knee", "ankle")]
        return tuple(per * 2)


@dataclass(frozen=True)
class HumanConfig:
    """Everything that defines the body: size, segment table, foot and contact."""

    body_mass: float
    height: float
    gravity: float
    segments: Segments
    foot: FootGeometry
    contact: ContactParameters
    joint_limits_deg: JointLimits

    def __post_init__(self) -> None:
        check_range("body_mass", self.body_mass, 0.0, 500.0, low_open=True)
        check_range("height", self.height, 0.0, 3.0, low_open=True)
        check_range("gravity", self.gravity, 0.0, 100.0)

    @classmethod
    def from_yaml(cls, path: str | Path | None = None) -> "HumanConfig":
        """Load from YAML; ``None`` loads the shipped ``configs/human/default.yaml``."""
        return load_config(cls, path, "human", "default.yaml", where="human")

    # ------------------------------------------------------------ derived values
    def mass(self, segment: str) -> float:
        """Mass of ``segment`` ('torso', 'thigh', 'shank', 'foot'), kg."""
        return getattr(self.segments, segment).mass_fraction * self.body_mass

    def length(self, segment: str) -> float:
        """Length of ``segment``, m (for the foot: the foot length used for its inertia)."""
        return getattr(self.segments, segment).length_fraction * self.height

    def inertia(self, segment: str) -> float:
        """Moment of inertia of ``segment`` about its COM, kg·m²: m (r_g L)²."""
        s = getattr(self.segments, segment)
        return self.mass(segment) * (s.gyration_fraction * self.length(segment)) ** 2

    @property
    def ankle_height(self) -> float:
        """Height of the ankle joint above the sole, m."""
        return self.foot.ankle_height_fraction * self.height

    @property
    def heel(self) -> tuple[float, float]:
        """Heel contact point relative to the ankle, (x, y) m."""
        return (-self.foot.heel_fraction * self.height, -self.ankle_height)

    @property
    def toe(self) -> tuple[float, float]:
        """Toe (metatarsal-head) contact point relative to the ankle, (x, y) m."""
        return (self.foot.toe_fraction * self.height, -self.ankle_height)

    @property
    def foot_com(self) -> tuple[float, float]:
        """Foot COM relative to the ankle, (x, y) m: on the ankle -> metatarsal-head line (Winter)."""
        f = self.segments.foot.com_fraction
        return (f * self.toe[0], f * self.toe[1])

    @property
    def leg_length(self) -> float:
        """Hip-to-sole height in upright standing, m (Hof's l for the margin of stability)."""
        return self.length("thigh") + self.length("shank") + self.ankle_height

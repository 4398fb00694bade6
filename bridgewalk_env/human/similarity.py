"""Dynamic similarity: how every physical quantity of a walker scales with its size.

Two walkers under the same gravity whose bodies differ by a mass ratio μ and a length
ratio λ (geometrically similar: Winter's segment fractions of mass and height) walk the
same dimensionless gait at the same Froude number if lengths scale with λ, times with
√λ (time unit √(L/g)), forces with μ (m g) and torques with μλ (m g L) — Alexander &
Jayes 1983, J. Zool. 201:135-152; DATA.md "Pedestrian populations". The contact law
scales with them (a pad compressed by the same fraction of the height under the body's
weight, :meth:`Similarity.contact`), so the equations of motion in units of (m, L, √(L/g))
are identical: ``tests/human/test_similarity.py`` walks a scaled body with scaled
gait, gains and time step to the reference's dimensionless trajectory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ..config import check_positive
from .anthropometry import ContactParameters, HumanConfig

__all__ = ["Similarity"]


@dataclass(frozen=True)
class Similarity:
    """The scale factors from a reference walker to a similar one.

    Parameters
    ----------
    mass_ratio : float
        μ = m / m_ref (> 0).
    length_ratio : float
        λ = H / H_ref (> 0).
    """

    mass_ratio: float = 1.0
    length_ratio: float = 1.0

    def __post_init__(self) -> None:
        check_positive("mass_ratio", self.mass_ratio)
        check_positive("length_ratio", self.length_ratio)

    @classmethod
    def between(cls, reference: HumanConfig, mass: float, height: float) -> "Similarity":
        """The scales from ``reference``'s body to one of ``mass`` kg and ``height`` m."""
        return cls(mass / reference.body_mass, height / reference.height)

    # ------------------------------------------------------------ unit scales
    @property
    def length(self) -> float:
        """λ: lengths, m."""
        return self.length_ratio

    @property
    def time(self) -> float:
        """√λ: times, s (the unit √(L/g) at equal g)."""
        return math.sqrt(self.length_ratio)

    @property
    def velocity(self) -> float:
        """λ / √λ = √λ: velocities, m/s."""
        return self.length / self.time

    @property
    def rate(self) -> float:
        """1 / √λ: angular velocities (rad/s) and frequencies (Hz)."""
        return 1.0 / self.time

    @property
    def force(self) -> float:
        """μ: forces, N (m g at equal g)."""
        return self.mass_ratio

    @property
    def torque(self) -> float:
        """μλ: torques, N·m, and rotational stiffnesses, N·m/rad."""
        return self.mass_ratio * self.length_ratio

    @property
    def rotational_damping(self) -> float:
        """μλ√λ: rotational dampings, N·m·s/rad."""
        return self.torque * self.time

    @property
    def stiffness(self) -> float:
        """μ / λ: translational stiffnesses, N/m."""
        return self.force / self.length

    @property
    def damping(self) -> float:
        """μ / √λ: translational dampings, N·s/m."""
        return self.force / self.velocity

    @property
    def identity(self) -> bool:
        """True for μ = λ = 1 (every scaled value then equals its reference bit for bit)."""
        return self.mass_ratio == 1.0 and self.length_ratio == 1.0

    # ------------------------------------------------------------ scaled objects
    def contact(self, c: ContactParameters) -> ContactParameters:
        """The contact law of the similar walker: k·μ/λ, b·μ/√λ, v0·√λ, c_hc/√λ (s/m), μ_friction."""
        return replace(c, stiffness=c.stiffness * self.stiffness, damping=c.damping * self.damping,
                       slip_velocity=c.slip_velocity * self.velocity,
                       hunt_crossley=c.hunt_crossley / self.velocity)

    def config(self, reference: HumanConfig) -> HumanConfig:
        """``reference``'s body scaled: mass μ·m, height λ·H, the same segment fractions and
        foot (fractions of height), the contact law scaled (:meth:`contact`)."""
        if self.identity:
            return reference
        return replace(reference, body_mass=reference.body_mass * self.mass_ratio,
                       height=reference.height * self.length_ratio, contact=self.contact(reference.contact))

"""A pedestrian: a person of a given body mass and height walking at a given pace.

The body is Winter's segment table (``configs/human/default.yaml``) at the pedestrian's
mass and height — the shipped 75-kg, 1.80-m body is the reference pedestrian — with the
heel pad scaled by dynamic similarity (:class:`~.similarity.Similarity`). Which gait and
gains such a person walks with is the gait family's business (layer 4,
:mod:`bridgewalk_env.gait.family`); this module only holds who walks.

Ranges (refused outside, before anything is built): body mass 45-120 kg, height
1.50-2.00 m (adults: DATA.md "Pedestrian populations", mass ≈ lognormal 75 ± 15 kg,
height ≈ N(1.75, 0.1) m), pace 1.5-2.4 Hz (footsteps per second; Živanović et al. 2007:
N(1.87, 0.19) Hz, Pachi & Ji 2005: 1.99 ± 0.17 Hz).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from ..config import ConfigError, check_range
from .anthropometry import HumanConfig
from .body import HumanBody
from .similarity import Similarity

__all__ = ["Pedestrian", "MASS_RANGE", "HEIGHT_RANGE", "PACE_RANGE"]

#: body mass, kg (DATA.md: adults, lognormal mean 75, SD 15)
MASS_RANGE = (45.0, 120.0)
#: standing height, m (DATA.md: adults, N(1.75, 0.1))
HEIGHT_RANGE = (1.50, 2.00)
#: pace (footsteps per second), Hz (DATA.md: N(1.87, 0.19); 1.99 ± 0.17)
PACE_RANGE = (1.5, 2.4)


@dataclass(frozen=True)
class Pedestrian:
    """Who walks: body mass, height and pace.

    Parameters
    ----------
    mass : float
        Body mass, kg, in ``MASS_RANGE``.
    height : float
        Standing height, m, in ``HEIGHT_RANGE``.
    pace : float or None
        Footsteps per second, Hz, in ``PACE_RANGE`` (the cadence the walker keeps, from its
        heel strikes); None: the gait family's pace for this height at the reference
        Froude number (the shipped gait's, scaled: :meth:`GaitFamily.reference_pace`).

    Raises
    ------
    ValueError
        A value outside its range or not finite (the message names the parameter and the
        range).
    """

    mass: float = 75.0
    height: float = 1.80
    pace: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", check_range("pedestrian.mass (kg)", self.mass, *MASS_RANGE))
        object.__setattr__(self, "height", check_range("pedestrian.height (m)", self.height, *HEIGHT_RANGE))
        if self.pace is not None:
            object.__setattr__(self, "pace", check_range("pedestrian.pace (Hz)", self.pace, *PACE_RANGE))

    @classmethod
    def from_mapping(cls, data: "Pedestrian | Mapping[str, Any]") -> "Pedestrian":
        """From ``{"mass": …, "height": …, "pace": …}`` (each optional); unknown keys are refused."""
        if isinstance(data, Pedestrian):
            return data
        if not isinstance(data, Mapping):
            raise ConfigError(f"pedestrian must be a mapping with keys mass, height, pace; got {data!r}")
        unknown = sorted(set(data) - {"mass", "height", "pace"})
        if unknown:
            raise ConfigError(f"unknown pedestrian key(s) {', '.join(map(str, unknown))}; valid keys: height, mass, pace")
        return cls(**dict(data))

    def similarity(self, reference: HumanConfig | None = None) -> Similarity:
        """The scales from the reference body (default: the shipped 75 kg, 1.80 m) to this one."""
        return Similarity.between(reference or HumanConfig.from_yaml(), self.mass, self.height)

    def config(self, reference: HumanConfig | None = None) -> HumanConfig:
        """The body's configuration: ``reference`` scaled to this mass and height."""
        reference = reference or HumanConfig.from_yaml()
        return self.similarity(reference).config(reference)

    def body(self, reference: HumanConfig | None = None) -> HumanBody:
        """The pedestrian's :class:`HumanBody`."""
        return HumanBody(self.config(reference))

    def to_dict(self) -> dict[str, float | None]:
        return {"mass": self.mass, "height": self.height, "pace": self.pace}

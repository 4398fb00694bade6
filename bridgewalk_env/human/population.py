"""A pedestrian population: body mass, height and pace drawn per person.

The distributions of DATA.md "Pedestrian populations", each truncated to the pedestrian
ranges (:mod:`.pedestrian`):

- body mass lognormal with mean 75 kg and SD 15 kg (adults);
- height normal, 1.75 ± 0.10 m;
- pace normal, 1.87 ± 0.19 Hz (Matsumoto; Živanović et al. 2007), further truncated to what
  the gait family walks at the drawn height (``pace_range``), so that every drawn person walks.

Truncation is exact (``scipy.stats.truncnorm``; the mass on the log scale), by inverse CDF,
so each draw takes one uniform per quantity from the given generator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.stats import truncnorm

from ..config import ConfigError, check_positive
from .pedestrian import HEIGHT_RANGE, MASS_RANGE, PACE_RANGE, Pedestrian

__all__ = ["Population"]


@dataclass(frozen=True)
class Population:
    """Who crosses: the distributions of body mass, height and pace (DATA.md)."""

    mass_mean: float = 75.0
    """kg, the lognormal's mean (adults)."""
    mass_sd: float = 15.0
    """kg, its standard deviation."""
    height_mean: float = 1.75
    """m."""
    height_sd: float = 0.10
    """m."""
    pace_mean: float = 1.87
    """Hz (Živanović et al. 2007)."""
    pace_sd: float = 0.19
    """Hz."""

    def __post_init__(self) -> None:
        for name in ("mass_mean", "mass_sd", "height_mean", "height_sd", "pace_mean", "pace_sd"):
            check_positive(f"population.{name}", getattr(self, name))

    def draw(self, rng: np.random.Generator,
             pace_range: Callable[[float], tuple[float, float]] | None = None) -> Pedestrian:
        """One pedestrian: mass, height, then pace (given the height), from ``rng``.

        ``pace_range(height) -> (low, high)``: the paces walkable at that height (the gait
        family's, :meth:`~bridgewalk_env.gait.family.GaitFamily.pace_range`), intersected
        with ``PACE_RANGE``.

        Raises
        ------
        ValueError
            No walkable pace at the drawn height inside ``PACE_RANGE``.
        """
        s2 = math.log(1.0 + (self.mass_sd / self.mass_mean) ** 2)  # lognormal with this mean and SD
        mu, s = math.log(self.mass_mean) - 0.5 * s2, math.sqrt(s2)
        mass = math.exp(_truncated(rng, mu, s, math.log(MASS_RANGE[0]), math.log(MASS_RANGE[1])))
        height = _truncated(rng, self.height_mean, self.height_sd, *HEIGHT_RANGE)
        lo, hi = PACE_RANGE
        if pace_range is not None:
            a, b = pace_range(height)
            lo, hi = max(lo, a), min(hi, b)
        if not lo < hi:
            raise ConfigError(f"no pace walkable at height {height:.3f} m inside {PACE_RANGE} Hz")
        pace = _truncated(rng, self.pace_mean, self.pace_sd, lo, hi)
        return Pedestrian(mass=min(max(mass, MASS_RANGE[0]), MASS_RANGE[1]),
                          height=min(max(height, HEIGHT_RANGE[0]), HEIGHT_RANGE[1]), pace=min(max(pace, lo), hi))


def _truncated(rng: np.random.Generator, mean: float, sd: float, lo: float, hi: float) -> float:
    """A normal(mean, sd) draw truncated to [lo, hi], by inverse CDF of one uniform."""
    a, b = (lo - mean) / sd, (hi - mean) / sd
    return float(truncnorm.ppf(rng.random(), a, b, loc=mean, scale=sd))

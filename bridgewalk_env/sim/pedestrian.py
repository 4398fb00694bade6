"""A pedestrian's walker: body, plan and baseline gains from the gait family.

:func:`pedestrian_walker` is what ``WalkSimulator(gait, pedestrian=...)`` (and with it
``ManBridgeSimulator``, ``bridgewalk simulate --mass --height --pace`` and the env's
``pedestrian=``) builds a person from:

- the body: :meth:`Pedestrian.body` (Winter's fractions at its mass and height, the heel
  pad scaled by dynamic similarity);
- the plan: :meth:`GaitFamily.plan` (the anchors around its Froude pace, scaled);
- the gains: the same anchors' gains interpolated with the same weights
  (:func:`~bridgewalk_env.control.baseline.interpolate_gains`) and scaled by similarity
  (:meth:`BaselineGains.scaled`: torques with m g L, dampings with m g L √(L/g)).

The reference pedestrian (75 kg, 1.80 m, pace None or its anchor's walked pace) gets the
shipped body, plan and gains, so it walks the shipped gait bit for bit.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Mapping

from ..control.baseline import BaselineGains, interpolate_gains, load_baseline_gains
from ..gait.family import GaitFamily
from ..gait.spline import GaitPlan
from ..human.anthropometry import HumanConfig
from ..human.body import HumanBody
from ..human.pedestrian import Pedestrian

__all__ = ["pedestrian_walker", "walked_pace"]


@lru_cache(maxsize=None)
def _gains(key: str) -> BaselineGains:
    return load_baseline_gains(key)


@lru_cache(maxsize=1)
def _reference() -> HumanConfig:
    return HumanConfig.from_yaml()


def pedestrian_walker(pedestrian: Pedestrian | Mapping[str, Any], gait: str = "normal"
                      ) -> tuple[Pedestrian, HumanBody, GaitPlan, BaselineGains]:
    """The pedestrian (its pace filled in), its body, plan and baseline gains for ``gait``.

    Raises
    ------
    ValueError
        An invalid pedestrian (the parameter and its range named), an unknown key, or a
        pace the family cannot walk at its height (the range at that height given).
    """
    ped = Pedestrian.from_mapping(pedestrian)
    family = GaitFamily.load(gait)
    reference = _reference()
    if abs(reference.height - family.reference_height) > 1e-12:
        raise ValueError(f"the gait family's anchors are for a {family.reference_height} m body, "
                         f"the reference body (configs/human/default.yaml) is {reference.height} m")
    weights, _ = family.locate(ped)  # refuses an unwalkable pace before anything is built
    ped = Pedestrian(ped.mass, ped.height, family.pace_of(ped))
    similarity = ped.similarity(reference)
    body = HumanBody(similarity.config(reference))
    plan = family.plan(ped, similarity)
    gains = interpolate_gains([_gains(family.anchors[i].gains) for i, _ in weights], [w for _, w in weights])
    return ped, body, plan, gains.scaled(similarity)


def walked_pace(summary: dict) -> float | None:
    """Heel strikes per second of a walk's :meth:`WalkSimulator.summary` (its ``cadence`` / 60):
    the pacing frequency, Hz (None before two strikes)."""
    cadence = summary.get("cadence")
    return None if cadence is None else cadence / 60.0

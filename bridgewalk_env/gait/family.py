"""The gait family: one gait (normal, legs-together) for every pedestrian's size and pace.

A family is a set of **anchors**, optimised plans of the reference body (75 kg, 1.80 m)
at different paces, each with its baseline gains (``configs/control/baseline.yaml``) and
the pace it is walked at by the closed loop (heel strikes per second over 30 footsteps
from the nominal start: the plan clock follows the body, so the walked pace is ≈ 2 % below
the plan's 1/T for the normal gait). They are listed in ``gait/data/family.json``.

A pedestrian (:class:`~bridgewalk_env.human.pedestrian.Pedestrian`) of height H asking
for pace f has the Froude pace f̂ = f √(H/g). Its plan is

1. the anchors' plans interpolated linearly in f̂ (joint angles at the same stride
   phases, touchdown phases, and footstep, step length and torso state in units of the
   reference body), between the two anchors around f̂; within ``PACE_MARGIN`` beyond the
   first or last anchor, that anchor walked faster or slower by the ratio of the paces
   (:meth:`GaitPlan.scaled`'s ``pace_ratio``);
   two neighbouring anchors with different gains are not mixed (a **gains switch**: two
   working gain sets can fall when mixed — the knee-band family's slow gains and the shipped
   ones fall at half and half on a plan each walks 20/20): between them the nearer is walked
   faster or slower by the ratio of the paces, as at the ends, by at most ``SWITCH_MARGIN``;
2. scaled to the pedestrian's size by dynamic similarity (:class:`~bridgewalk_env.human.similarity.Similarity`:
   lengths ·λ, times ·√λ), which keeps f̂.

A pace outside ``[f̂_first (1 − PACE_MARGIN), f̂_last (1 + PACE_MARGIN)] √(g/H)`` is refused
with the range at that height (:meth:`GaitFamily.pace_range`) rather than walked into a
fall. The pace is the **pacing frequency** of bridge engineering: heel strikes per second
(for legs-together two per footstep).

The step length follows from the anchors: at the reference height it is the anchors'
(step length rising with pace, as measured, e.g. the walk ratio — step length over
cadence — about constant over speeds: Sekiya & Nagasaki 1998, Gait Posture 7:225-227), and
at other heights it scales with H at equal f̂ (Froude), so at a given pace in Hz a taller
person takes longer steps and a shorter one shorter steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from ..human.pedestrian import Pedestrian
from ..io import read_json
from .library import check_gait, load_gait
from .spline import GaitPlan

__all__ = ["Anchor", "GaitFamily", "FAMILY_FORMAT", "FAMILY_VERSION", "PACE_MARGIN", "SWITCH_MARGIN", "family_path"]

FAMILY_FORMAT = "bridgewalk-gait-family"
FAMILY_VERSION = 1
#: how far beyond its first or last anchor a family walks by time-scaling that anchor, as a
#: fraction of the Froude pace (the shipped normal anchor walked 0.90-1.10× its pace keeps
#: 30 footsteps and 5/5 perturbed starts, but its force grows extra maxima beyond ±2 %:
#: docs/pedestrians.md)
PACE_MARGIN = 0.01
#: how far an anchor next to a gains switch is time-scaled at most, as a fraction of the
#: Froude pace: neighbours with different gains lie within 2 SWITCH_MARGIN (the shipped
#: plan walked 0.981x and the slow gains' normal_k173 1.019x its pace, the midpoint of their
#: switch: within 0.6 % of the asked pace, 10/10 perturbed starts each;
#: tools/family/README.md)
SWITCH_MARGIN = 0.02


def family_path() -> Path:
    """The shipped family file, ``bridgewalk_env/gait/data/family.json``."""
    return Path(__file__).resolve().parent / "data" / "family.json"


@dataclass(frozen=True)
class Anchor:
    """One optimised plan of the reference body in the family."""

    plan: str
    """The gait file: a shipped gait's name or a file name in ``gait/data/``."""
    gains: str
    """Its key in ``configs/control/baseline.yaml``."""
    walked_pace: float
    """Heel strikes per second of the closed loop on rigid ground (30 footsteps, nominal start), Hz."""

    def load_plan(self) -> GaitPlan:
        return _plan(self.plan)


@lru_cache(maxsize=None)
def _plan(name: str) -> GaitPlan:
    path = Path(__file__).resolve().parent / "data" / name
    return load_gait(path if name.endswith(".json") else name)


class GaitFamily:
    """The anchors of one gait and how a pedestrian's plan is made from them.

    Parameters
    ----------
    gait : str
        'normal' or 'legs-together'.
    anchors : sequence of Anchor
        At least one, ascending in ``walked_pace``, all with the same stride phases and
        number of touchdowns.
    reference_height : float
        Height of the anchors' body, m.
    gravity : float
        m/s².
    source : str
        Where the family was read from (for messages).
    """

    def __init__(self, gait: str, anchors, reference_height: float, gravity: float, source: str = "family"):
        self.gait = check_gait(gait)
        self.anchors = tuple(anchors)
        self.reference_height = float(reference_height)
        self.gravity = float(gravity)
        self.source = source
        if not self.anchors:
            raise ValueError(f"{source}: gait {gait!r} has no anchors")
        paces = [a.walked_pace for a in self.anchors]
        if any(not (p > 0 and math.isfinite(p)) for p in paces) or np.any(np.diff(paces) <= 0):
            raise ValueError(f"{source}: the anchors of {gait!r} must have ascending positive walked_pace, got {paces}")
        for a, b in zip(self.anchors[:-1], self.anchors[1:]):
            if a.gains != b.gains and b.walked_pace > a.walked_pace * (1.0 + 2.0 * SWITCH_MARGIN):
                raise ValueError(
                    f"{source}: neighbouring anchors {a.plan!r} and {b.plan!r} of {gait!r} have different gains "
                    f"({a.gains!r}, {b.gains!r}) and walked paces {a.walked_pace:.4f} and {b.walked_pace:.4f} Hz, "
                    f"more than 2 x SWITCH_MARGIN = {2 * SWITCH_MARGIN:g} apart (a gains switch is not interpolated)")

    @classmethod
    def load(cls, gait: str, path: str | Path | None = None) -> "GaitFamily":
        """The family of ``gait`` from ``path`` (default: the shipped ``family.json``)."""
        return _load(check_gait(gait), str(path or family_path()))

    # --------------------------------------------------------------- paces
    def froude(self, pace: float, height: float) -> float:
        """f √(H / g), dimensionless."""
        return pace * math.sqrt(height / self.gravity)

    @property
    def froude_range(self) -> tuple[float, float]:
        """The Froude paces the family walks, (low, high)."""
        lo = self.froude(self.anchors[0].walked_pace, self.reference_height)
        hi = self.froude(self.anchors[-1].walked_pace, self.reference_height)
        return lo * (1.0 - PACE_MARGIN), hi * (1.0 + PACE_MARGIN)

    def pace_range(self, height: float) -> tuple[float, float]:
        """The paces (Hz) a pedestrian of ``height`` m can walk this gait at, (low, high)."""
        k = math.sqrt(self.gravity / height)
        lo, hi = self.froude_range
        return lo * k, hi * k

    def reference_pace(self, height: float) -> float:
        """The pace (Hz) of a pedestrian of ``height`` at the shipped gait's Froude pace (its
        anchor, or the first): the pace of :class:`Pedestrian` ``pace=None``."""
        anchor = next((a for a in self.anchors if a.plan == self.gait), self.anchors[0])
        return anchor.walked_pace * math.sqrt(self.reference_height / height)

    def pace_of(self, pedestrian: Pedestrian) -> float:
        """The pedestrian's pace, Hz (its own, or :meth:`reference_pace` for None)."""
        return self.reference_pace(pedestrian.height) if pedestrian.pace is None else pedestrian.pace

    def locate(self, pedestrian: Pedestrian) -> tuple[tuple[tuple[int, float], ...], float]:
        """Which anchors make the pedestrian's plan: ((anchor index, weight), …) and the pace
        ratio applied on top (1 between anchors, but at a gains switch).

        Raises
        ------
        ValueError
            The pace is outside :meth:`pace_range` at the pedestrian's height (the message
            gives that range and the family's Froude range).
        """
        pace = self.pace_of(pedestrian)
        f = self.froude(pace, pedestrian.height)
        lo, hi = self.froude_range
        tol = 1e-12  # relative: the ends of pace_range map back onto the Froude range's ends
        if not lo * (1.0 - tol) <= f <= hi * (1.0 + tol):
            plo, phi = self.pace_range(pedestrian.height)
            raise ValueError(
                f"pedestrian.pace {pace:.4g} Hz at height {pedestrian.height:.3g} m is outside the {self.gait} gait "
                f"family: at this height it walks {plo:.3f}-{phi:.3f} Hz (Froude pace f·sqrt(H/g) "
                f"{lo:.4f}-{hi:.4f}; {len(self.anchors)} anchor(s) in {self.source})")
        f = min(max(f, lo), hi)
        fa = [self.froude(a.walked_pace, self.reference_height) for a in self.anchors]
        if f <= fa[0]:
            return ((0, 1.0),), f / fa[0]
        if f >= fa[-1]:
            return ((len(fa) - 1, 1.0),), f / fa[-1]
        i = int(np.searchsorted(fa, f, side="right")) - 1
        if self.anchors[i].gains != self.anchors[i + 1].gains:  # a gains switch: the nearer, time-scaled
            j = i if f - fa[i] <= fa[i + 1] - f else i + 1
            return ((j, 1.0),), f / fa[j]
        w = (f - fa[i]) / (fa[i + 1] - fa[i])
        return ((i, 1.0 - w), (i + 1, w)) if w > 0.0 else ((i, 1.0),), 1.0

    # --------------------------------------------------------------- plans
    def plan(self, pedestrian: Pedestrian, similarity) -> GaitPlan:
        """The pedestrian's plan (see the module docstring); ``similarity`` is
        ``pedestrian.similarity()`` (passed in so that the body is read once).

        The reference pedestrian at a shipped anchor's walked pace gets that anchor's plan
        object itself (bit for bit)."""
        weights, ratio = self.locate(pedestrian)
        plans = [self.anchors[i].load_plan() for i, _ in weights]
        base = plans[0] if len(plans) == 1 else _interpolate(plans, [w for _, w in weights], self.gait)
        return base.scaled(similarity, ratio)


def _interpolate(plans: list[GaitPlan], weights: list[float], name: str) -> GaitPlan:
    """Σ w_i plan_i of plans of the same body: angles, torso state, footstep, step length and
    touchdowns; the record's foot model (the same in all, else refused)."""
    first = plans[0]
    for p in plans[1:]:
        if p.phases.shape != first.phases.shape or np.any(p.phases != first.phases):
            raise ValueError(f"family anchors {first.name!r} and {p.name!r} have different stride phases")
        if len(p.touchdowns) != len(first.touchdowns):
            raise ValueError(f"family anchors {first.name!r} and {p.name!r} have different numbers of touchdowns")
    models = [p.meta.get("optimisation", {}).get("foot_model") for p in plans]
    if any(m != models[0] for m in models[1:]):
        raise ValueError(f"family anchors of {name!r} were optimised for different foot models")

    def mix(values):
        return sum(w * np.asarray(v, dtype=float) for w, v in zip(weights, values))

    meta: dict[str, Any] = {"family": [p.meta.get("file", p.name) for p in plans], "weights": list(weights)}
    if models[0] is not None:
        meta["optimisation"] = {"foot_model": dict(models[0])}
    return GaitPlan(name, float(mix([p.step_time for p in plans])), first.phases,
                    mix([p.points for p in plans]), mix([p.torso for p in plans]),
                    float(mix([p.step_length for p in plans])),
                    tuple(float(v) for v in mix([p.touchdowns for p in plans])), meta)


@lru_cache(maxsize=None)
def _load(gait: str, path: str) -> GaitFamily:
    p = Path(path)
    data = read_json(p, "gait family file")
    if not isinstance(data, dict) or data.get("format") != FAMILY_FORMAT or data.get("version") != FAMILY_VERSION:
        raise ValueError(f"{p} is not a {FAMILY_FORMAT} file of version {FAMILY_VERSION}")
    try:
        ref = data["reference"]
        entry = data["gaits"][gait]
        anchors = [Anchor(str(a["plan"]), str(a["gains"]), float(a["walked_pace"])) for a in entry["anchors"]]
        return GaitFamily(gait, anchors, float(ref["height"]), float(ref["gravity"]), source=str(p))
    except (KeyError, TypeError) as exc:
        raise ValueError(f"gait family file {p} is incomplete: {exc!r}") from None


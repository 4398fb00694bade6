"""What the agent sees: the kernel's flat observation in the configured units and form.

The compiled step (:mod:`.vector_kernel`) always writes the flat float32 observation
with contact forces in N. :class:`ObservationFormat` turns it into what the env returns,
for the single env and the vector env alike:

- ``force_units``: ``newton`` returns it as it is (BridgeWalk-v0, bit for bit);
  ``body_weight`` divides the ``contact_forces`` block by the walker's weight m g;
- ``observation``: ``flat`` one ``Box``; ``dict`` a ``Dict`` of the named blocks of
  ``observation_structure`` in its order, whose values concatenate to the flat vector
  (``gymnasium.spaces.flatten`` of the Dict gives it back, bit for bit).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from . import vector_kernel as VK
from ..human.pedestrian import HEIGHT_RANGE, MASS_RANGE, PACE_RANGE
from .batch import observation_layout
from .config import EnvConfig

__all__ = ["ObservationFormat", "observation_space", "FORCE_BLOCK", "BODY_WEIGHT_UNIT"]

#: the block whose unit ``force_units`` sets
FORCE_BLOCK = "contact_forces"
#: unit name of a force in body weights (``observation_units``)
BODY_WEIGHT_UNIT = "body weight"


def observation_space(privileged: bool, population: bool = False) -> spaces.Box:
    """The flat observation Box: ±inf except the phase (sin/cos in [-1, 1]), the compliance (≥ 0)
    and the pedestrian's mass, height and pace (their ranges).

    Parameters
    ----------
    privileged : bool
        With the bridge block (44 entries instead of 39).
    population : bool
        Privileged with a population drawn per episode: with the pedestrian block (47).
    """
    n = len(observation_layout(privileged, population)[1])
    low = np.full(n, -np.inf, dtype=np.float32)
    high = np.full(n, np.inf, dtype=np.float32)
    low[17:19], high[17:19] = -1.0, 1.0
    if privileged:
        low[43] = 0.0
    if n > VK.OBS_PRIVILEGED:
        for k, (lo, hi) in enumerate((MASS_RANGE, HEIGHT_RANGE, PACE_RANGE)):
            low[VK.OBS_PRIVILEGED + k], high[VK.OBS_PRIVILEGED + k] = lo, hi
    return spaces.Box(low, high, dtype=np.float32)


class ObservationFormat:
    """The observation as the env returns it, from the kernel's flat array.

    Parameters
    ----------
    config : EnvConfig
        ``privileged``, ``force_units`` and ``observation`` are read.
    weight : float
        The walker's weight m g, N (the unit of ``force_units: body_weight``).

    Attributes
    ----------
    structure : dict[str, int]
        Block name → length, in the order of the flat vector.
    slices : dict[str, slice]
        Block name → its entries in the flat vector.
    names, units : tuple[str, ...]
        Per entry of the flat vector; forces in ``"N"`` or ``"body weight"``.
    space : Box or Dict
        The single env's observation space.
    """

    def __init__(self, config: EnvConfig, weight: float):
        if not weight > 0:
            raise ValueError(f"weight must be > 0 N, got {weight!r}")
        population = config.randomization.population is not None
        self.structure, names = observation_layout(config.privileged, population)
        self.slices: dict[str, slice] = {}
        start = 0
        for name, size in self.structure.items():
            self.slices[name] = slice(start, start + size)
            start += size
        self.force_scale = 1.0 if config.force_units == "newton" else 1.0 / float(weight)
        forces = self.slices[FORCE_BLOCK]
        unit = "N" if config.force_units == "newton" else BODY_WEIGHT_UNIT
        self.names = tuple(n for n, _ in names)
        self.units = tuple(unit if forces.start <= k < forces.stop else u for k, (_, u) in enumerate(names))
        self.is_dict = config.observation == "dict"
        self.flat_space = observation_space(config.privileged, population)
        if self.is_dict:
            low, high = self.flat_space.low, self.flat_space.high
            # a sequence of pairs keeps the documented block order (a plain dict would be sorted)
            self.space = spaces.Dict([(name, spaces.Box(low[sl], high[sl], dtype=np.float32))
                                      for name, sl in self.slices.items()])
        else:
            self.space = self.flat_space

    def __call__(self, raw: np.ndarray, weights=None) -> np.ndarray | dict[str, np.ndarray]:
        """The returned observation of a flat ``raw`` (n_obs,) or (n_env, n_obs) float32 array.

        ``weights``: the walkers' weights m g, N — a float, or (n_env,) for a batch of walkers
        of different sizes; None: the ``weight`` given at construction.
        Always a new array (or dict of new arrays): ``raw`` is left unchanged.
        """
        out = raw.copy()
        if self.force_scale != 1.0:
            sl = self.slices[FORCE_BLOCK]
            # in float32, as a Python float scale multiplies a float32 array (bit for bit the same)
            scale = self.force_scale if weights is None else (1.0 / np.asarray(weights, dtype=float)).astype(np.float32)
            out[..., sl] = raw[..., sl] * (scale[..., None] if np.ndim(scale) else scale)
        if not self.is_dict:
            return out
        return {name: out[..., sl].copy() for name, sl in self.slices.items()}

    def row(self, obs: Any, i: int) -> np.ndarray | dict[str, np.ndarray]:
        """Env ``i``'s observation (a copy) from a batched one returned by :meth:`__call__`."""
        if self.is_dict:
            return {name: v[i].copy() for name, v in obs.items()}
        return obs[i].copy()

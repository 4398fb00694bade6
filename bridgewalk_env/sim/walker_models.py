"""Per-walker kernel arrays of n walkers: who each walker is, for one compiled call over all.

:class:`WalkerModels` stacks, walker by walker, what :func:`~.walk.walk` takes of a
:class:`~.simulator.WalkSimulator` — the plan's spline, its footstep, the feed-forward table,
the gains, the touchdowns and the body model — so that n walkers of different sizes and
paces (pedestrians) advance in one compiled loop (the env's batch; crowds). Row i is walker
i's; :meth:`WalkerModels.set` replaces one (a new pedestrian at an episode's reset).

The feed-forward tables differ in length with the footstep: they sit in an (n, R, 5) array
with ``uff_rows[i]`` valid rows each (the kernel takes ``uff[i, :uff_rows[i]]``); R grows
when a longer table comes.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..human.kernels import set_model_row, stack_models

__all__ = ["WalkerModels"]


class WalkerModels:
    """The kernel arrays of n walkers, all first the ``template``'s.

    Parameters
    ----------
    n : int
    template : WalkSimulator
    law : callable, optional
        ``(uff, gains) -> (uff, gains)`` applied to every walker's controller arrays (the
        env's full-torque mode, :func:`bridgewalk_env.envs.batch.full_torque_law`).
    """

    def __init__(self, n: int, template, law: Callable | None = None):
        self.n = int(n)
        self.law = law
        self.dt = template.dt
        self.breaks = np.repeat(template.breaks[None], n, axis=0)
        self.coefs = np.repeat(template.coefs[None], n, axis=0)
        self.step_time = np.full(n, template.plan.step_time)
        uff, gains = self._law(template)
        self.uff = np.repeat(uff[None], n, axis=0)
        self.uff_rows = np.full(n, uff.shape[0], dtype=np.int64)
        self.gains = np.repeat(gains[None], n, axis=0)
        self.touchdowns = np.repeat(template.touchdowns[None], n, axis=0)
        self.body = stack_models([template.body.tree] * n)
        self.simulators = [template] * n

    def _law(self, sim) -> tuple[np.ndarray, np.ndarray]:
        return (sim.uff, sim.gain_array) if self.law is None else self.law(sim.uff, sim.gain_array)

    def set(self, i: int, sim) -> None:
        """Make walker i the walker of ``sim`` (its plan, gains, body).

        Raises
        ------
        ValueError
            A physics substep or plan shape (supporting points, touchdowns) other than the
            batch's: those must be common to all walkers.
        """
        if sim.dt != self.dt:
            raise ValueError(f"walker {i}: substep {sim.dt} s differs from the batch's {self.dt} s")
        if sim.breaks.shape != self.breaks.shape[1:] or sim.touchdowns.shape != self.touchdowns.shape[1:]:
            raise ValueError(f"walker {i}: its plan has {sim.breaks.size - 1} supporting points and "
                             f"{sim.touchdowns.size} touchdowns, the batch's {self.breaks.shape[1] - 1} and "
                             f"{self.touchdowns.shape[1]}")
        uff, gains = self._law(sim)
        if uff.shape[0] > self.uff.shape[1]:  # a longer footstep: room for its table
            grown = np.zeros((self.n, uff.shape[0], self.uff.shape[2]))
            grown[:, :self.uff.shape[1]] = self.uff
            self.uff = grown
        self.breaks[i] = sim.breaks
        self.coefs[i] = sim.coefs
        self.step_time[i] = sim.plan.step_time
        self.uff[i, :uff.shape[0]] = uff
        self.uff[i, uff.shape[0]:] = 0.0
        self.uff_rows[i] = uff.shape[0]
        self.gains[i] = gains
        self.touchdowns[i] = sim.touchdowns
        set_model_row(self.body, i, sim.body.tree)
        self.simulators[i] = sim

    def kernel_args(self) -> tuple:
        """(dt, breaks, coefs, step_time, uff, uff_rows, gains, touchdowns, body) for the batch kernel."""
        return (self.dt, self.breaks, self.coefs, self.step_time, self.uff, self.uff_rows, self.gains,
                self.touchdowns, self.body)

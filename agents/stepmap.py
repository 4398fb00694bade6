"""Floquet multiplier of the stride map of BridgeWalk-v0's closed loop with any controller.

:func:`controller_floquet` measures how fast the walk forgets a small perturbation, per
stride, for a controller acting every control step (10 ms) of the env's engine
(:class:`bridgewalk_env.envs.batch.WalkerBatch`): the baseline (:class:`~agents.baseline.
BaselinePolicy`, zero residual) or a learned residual policy (``LearnedController``),
anything with SB3's ``predict(obs, deterministic=True)``. Nominal start (env config
``perturb=False``), on rigid ground (a bridge of compliance 0.01, 100x stiffer than the
nominal deck, as ``agents.evaluation`` takes "rigid") or on a bridge of a given compliance.

**Method: finite-difference Jacobians of the sampled closed loop, multiplied over strides.**
The closed loop is a discrete map F (one control step: the policy's action on the
observation, held over ``ctrl_dt / dt`` physics substeps). Its state at a control instant
is the walker (q without x2 — the walk is invariant to a shift in x on rigid ground — q̇,
plan clock), the bridge modal state (η, η̇: coordinates on a bridge only; on the
rigid-ground deck its ~100 Hz modes die out within the stride and are carried along,
not perturbed) and, for a learned policy, the observation's contact forces (the mean of
the last control step: a memory the policy reads; ``obs_memory``). The controller state of
the walk kernel (the feet's unloaded timers and the last substep's contact forces) acts
only through threshold tests and the legs' load shares, exactly 0 / 1 with the right foot
in the air; it is copied from the reference, not perturbed (as ``BaselineStepMap``).

*Section*: the first control instant at which the right foot's lowest contact point is at
or below ``section_height`` (20 mm) above the surface under it, descending, after the foot
has been unloaded for ``arm_time`` (0.3 s: mid-swing clearance dips to ~11 mm near 0.13 s):
20–30 ms before the right heel strike, the foot in the air. The reference walker walks
``n_settle`` strides from the nominal start; at each of its next ``n_strides`` section
instants t_k the 2d finite-difference walkers are set to copies of its full state, ±ε on
one coordinate each, and everybody is stepped with the controller to the reference's next
section instant t_(k+1) (N_k control steps, 101 or 102 for the normal gait: the orbit's
period, ≈ 101.5 control steps, is not a multiple of 10 ms). J_k = ∂X(t_(k+1))/∂X(t_k) by
central differences; the result is

    max_modulus = |λ_max(J_K ⋯ J_1)|^(1/K)   (K = n_strides),

the per-stride contraction of the slowest mode along the walked trajectory. Why a
product: the section instant sits a fraction Δ_k ∈ [0, 1) of a control step after the
height crossing, and Δ drifts from stride to stride (by ~0.5 step), so one J_k spans
N_k·h ≠ one period and its eigenvalues are off by ~1 % per step of mismatch (measured:
0.672, 0.680, 0.688, 0.700 for N = 100…103 from one section). The product telescopes to
Φ(Δ_K) M^K Φ(Δ_0)^(-1) (M the one-period monodromy at the crossing): the mismatch enters
once, not per stride, so its effect on the per-stride number falls like 1/K.

Why no multiplier 1 (the time-shift direction of an autonomous flow): the walk kernel
snaps the plan clock to the planned touchdown at the substep where the landing is
detected, so a sub-millisecond time shift of the body is, on the smooth branch that
ε differentiates, a lag of the body behind the plan, which the controller corrects.

*Steps*: the body coordinates in SI units (m, rad, m/s, rad/s, s) with ε absolute (scale 1,
as ``BaselineStepMap``), bridge modes scaled by the static modal deflection under the body
weight at midspan (and ω_k times it), the contact-force memory by the body weight with
step max(ε, 1e-4) (it enters only through the policy, smoothly, and the observation is
float32: a 1e-6·W step would be ~10 % float32 rounding).

**The discrete simulator (known limit, as in ``sim.stride_map``).** Contact onset and
the phase reset happen at whole 1 ms substeps, so the map is piecewise smooth: ε must be
small enough that no perturbed walker moves an onset across a substep (ε = 1e-6 default;
``check`` recomputes with ε/10 — agreement shows one smooth branch). The float32
observation quantises what a learned policy sees (1 ulp ≈ 6e-8 rad at 1 rad, 5e-7 rad/s at
5 rad/s), so for a learned policy a ~1e-6 step is resolved only to ~10 %: compare eps and
the check, and use the decay check (below) when they disagree. Measured on an early PPO
policy (trained on c in [1, 300]): 1.03 (ε = 1e-6), 1.58 (1e-7), 1.21 (1e-5), decay walkers
0.81 / 0.97; on the shipped policy (``pretrained/``): 0.52 (1e-6), 1.87 (1e-7), decay 0.61 /
0.62 — no clean linear range between float32 rounding and contact jumps, so such a number
is qualitative, unlike the baseline's.

**Check: perturbation decay.** Two extra walkers start at the first map section with a
perturbation of size ``decay_delta`` (along x2_dot — the walking speed, the slowest mode
of the baseline — and along a fixed random direction) and are never reset; their distance
max_j |X_j − X_ref,j| / scale_j at the reference's section instants, fitted by
:func:`bridgewalk_env.analysis.floquet.decay_rate`, estimates the same rate independently
of the differencing (``check["decay_rate_speed"]``, ``check["decay_rate_random"]``).

Validation (docs/experiments.md, "Stability measures"; the current numbers are in
``pretrained/report.json``, ``controllers.<name>.floquet``). With zero residual the env's
loop is the simulator's bit for bit (same walk kernel; a 10 ms hold of a zero residual
is no hold). Baseline, rigid ground, current gait: 0.588 (K = 6; ε/10 the same; the decay
walkers 0.61 / 0.57). The section is the one of :mod:`bridgewalk_env.sim.stride_map`
(20 mm here); what differs from ``BaselineStepMap`` is the map, not the controller: it
restarts the simulator at every section, so its 1 ms substep grid is re-aligned with the
section each stride, and on the smooth branch its Jacobian depends on that alignment
(0.44 … 0.68 for section heights 3.6 … 10 mm on the previous gait); the walk itself
keeps a drifting alignment (for the current normal gait the aligned map has no fixed
point: tests/analysis/test_stability.py). This module measures the walk as the env runs
it. Its machinery is checked by the decay walkers: over 30 strides a 1e-6 speed
perturbation follows J_K ⋯ J_1 δ to 3 decimals of log10 (linear regime, no jumps).
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from bridgewalk_env.analysis.floquet import decay_rate
from bridgewalk_env.bridge.compliance import nominal_bridge
from bridgewalk_env.sim.stride_map import crosses_section, foot_clearance, mode_scale, section_names

from .evaluation import act

__all__ = ["controller_floquet", "RIGID_COMPLIANCE", "SECTION_HEIGHT", "ARM_TIME", "DEFAULT_EPS"]

#: compliance standing for rigid ground (``agents.evaluation.MarginSettings.rigid_compliance``)
RIGID_COMPLIANCE = 0.01
#: right-foot height of the section, m (descending; the first control instant at or below it)
SECTION_HEIGHT = 0.02
#: the section is armed once the right foot has been unloaded this long, s
ARM_TIME = 0.3
#: default finite-difference step (absolute, SI units of the body coordinates)
DEFAULT_EPS = 1e-6
#: smallest relative step of the contact-force memory (times the body weight)
_MEMORY_EPS = 1e-4
#: observation slots of the contact forces (heel_r, toe_r, heel_l, toe_l × Fx, Fy)
_OBS_GRF = slice(31, 39)


class _NoSection(RuntimeError):
    pass


class _Fell(RuntimeError):
    pass


def _is_baseline(controller) -> bool:
    from .baseline import BaselinePolicy

    return isinstance(controller, BaselinePolicy)


class _Loop:
    """The reference walker and its copies in one :class:`WalkerBatch`, stepped with the controller."""

    def __init__(self, controller, n: int, compliance: float, config):
        from bridgewalk_env.envs.batch import WalkerBatch

        self.controller = controller
        self.b = WalkerBatch(n, config)
        for i in range(n):
            self.b.start(i, compliance, 0)  # perturb=False: the seed is not used
        self.b.observe(np.ones(n, dtype=bool))
        self.action = np.zeros((n, 6))
        self.steps = 0

    def height(self, i: int) -> float:
        """Lowest right-foot contact point of walker i above the surface under it, m."""
        b = self.b
        sh = b.deck
        return foot_clearance(b.body, b.q[i], b.eta[i], b.etad[i], sh)

    def step(self, mask: np.ndarray) -> None:
        from bridgewalk_env.envs import vector_kernel as VK

        b = self.b
        self.action[:] = act(self.controller, b.obs)
        b.step(mask, self.action)
        self.steps += 1
        bad = mask & ((b.status == VK.FELL) | (b.status == VK.NON_FINITE))
        if bad[0]:
            raise _Fell(f"the reference walker fell ({'non-finite' if b.status[0] == VK.NON_FINITE else 'fell'}) "
                        f"at x2 = {b.q[0, 0]:.2f} m after {self.steps} control steps")
        if bad.any():
            raise _Fell(f"perturbed walker(s) {np.flatnonzero(bad).tolist()} fell: the perturbation is too large")

    def to_section(self, mask: np.ndarray, height: float, arm_time: float, max_steps: int) -> int:
        """Step the masked walkers until the reference (walker 0) is at its next section instant;
        returns the control steps taken."""
        b = self.b
        h_prev = None
        for k in range(1, max_steps + 1):
            self.step(mask)
            armed = b.ctrl_state[0, 0] >= arm_time  # the right foot's unloaded time
            h = self.height(0) if armed else None
            if armed and crosses_section(h_prev, h, height):
                return k
            h_prev = h
        raise _NoSection(f"the reference walker did not reach the section within {max_steps} control steps")

    def copy_reference(self, idx: np.ndarray) -> None:
        b = self.b
        for arr in (b.q, b.qd, b.clock, b.ctrl_state, b.eta, b.etad, b.grf, b.u, b.deck_y, b.obs, b.t, b.status):
            arr[idx] = arr[0]


def _layout(n_modes: int, with_modes: bool, with_memory: bool) -> list[str]:
    memory = [f"obs_{p}_f{ax}" for p in ("heel_r", "toe_r", "heel_l", "toe_l") for ax in "xy"] if with_memory else []
    return section_names(n_modes, clock="clock", with_modes=with_modes, memory=tuple(memory))


def controller_floquet(controller=None, compliance: float | None = None, gait: str = "normal", *,
                       n_strides: int = 6, n_settle: int = 8, eps: float = DEFAULT_EPS, check: bool = True,
                       decay: bool = True, decay_delta: float = 1e-6, obs_memory: bool | None = None,
                       section_height: float = SECTION_HEIGHT, arm_time: float = ARM_TIME,
                       env_kwargs: dict[str, Any] | None = None, _jacobians: list | None = None) -> dict[str, Any]:
    """Largest Floquet multiplier per stride of the env's closed loop with ``controller``.

    Method, section and limits: module docstring.

    Parameters
    ----------
    controller : object with ``predict(obs, deterministic=True) -> (actions, state)``, optional
        On raw observations (n, obs_dim) -> actions (n, 6) in [-1, 1] (clipped). Default the
        baseline (:class:`~agents.baseline.BaselinePolicy`).
    compliance : float, optional
        None: rigid ground (compliance :data:`RIGID_COMPLIANCE`, modes not perturbed); else
        that bridge, with its modal state as coordinates (no periodic orbit there: the
        multiplier is the local contraction at the walked position, see
        ``sim.stride_map.BaselineStepMap``).
    gait : str
        The env's gait.
    n_strides : int
        Strides K whose Jacobians are multiplied (>= 1). Cost: K strides of 2d (4d with
        ``check``) + 3 walkers, after n_settle strides of one; on an idle core the default
        (K = 6, check) takes ~15 s, ``n_strides=2, check=False, decay=False`` ~5 s. The
        product of any 6 consecutive strides of the baseline gives 0.735 … 0.743, of 4
        0.72 … 0.75, of 2 0.71 … 0.78, one stride 0.67 … 0.79 (the section-instant offset).
    n_settle : int
        Strides walked from the nominal start before the first section (>= 1).
    eps : float
        Finite-difference step (> 0), absolute for the body coordinates.
    check : bool
        Also compute the product with ε/10 (``check["max_modulus_eps_div_10"]``).
    decay : bool
        Run the perturbation-decay check (two extra walkers).
    decay_delta : float
        Size of the decay check's initial perturbation (scaled units).
    obs_memory : bool, optional
        Treat the observation's contact forces as coordinates. Default: yes, except for
        the baseline (which does not read the observation).
    section_height, arm_time : float
        The section (m, s).
    env_kwargs : dict, optional
        Env config overrides (``perturb`` is always False).

    Returns
    -------
    dict (JSON-serialisable)
        ``status`` ('ok', 'fell' or 'no_section'; ``max_modulus`` None unless 'ok',
        ``message`` says what happened), ``max_modulus``, ``method``, ``eps``,
        ``n_strides``, ``n_settle``, ``section``, ``ground``, ``compliance``, ``gait``,
        ``coordinates`` (names), ``multipliers_abs`` (|λ| of the product, per stride,
        largest first, top 6), ``per_stride`` (control steps and max |λ(J_k)| of each
        stride), ``check`` (ε/10 product, decay rates), ``time_s``, ``controller``.
    """
    from bridgewalk_env.envs.config import load_env_config

    from .baseline import BaselinePolicy

    t_start = time.perf_counter()
    controller = BaselinePolicy() if controller is None else controller
    if int(n_strides) != n_strides or n_strides < 1:
        raise ValueError(f"n_strides must be an integer >= 1, got {n_strides!r}")
    if int(n_settle) != n_settle or n_settle < 1:
        raise ValueError(f"n_settle must be an integer >= 1, got {n_settle!r}")
    if not (math.isfinite(eps) and eps > 0):
        raise ValueError(f"eps must be a finite number > 0, got {eps!r}")
    if not (math.isfinite(decay_delta) and decay_delta > 0):
        raise ValueError(f"decay_delta must be a finite number > 0, got {decay_delta!r}")
    if compliance is not None and not (math.isfinite(compliance) and compliance > 0):
        raise ValueError(f"compliance must be a finite number > 0, got {compliance!r}")
    n_strides, n_settle = int(n_strides), int(n_settle)
    kw = dict(env_kwargs or {})
    kw.update(gait=gait, perturb=False)
    config = load_env_config(None, **kw)
    rigid = compliance is None
    c = RIGID_COMPLIANCE if rigid else float(compliance)
    with_memory = (not _is_baseline(controller)) if obs_memory is None else bool(obs_memory)

    # one batch: reference, 2d walkers at eps (+ 2d at eps/10), 2 decay walkers
    bridge = nominal_bridge().with_compliance(c)
    n_modes = int(bridge.omega.shape[0])
    names = _layout(n_modes, not rigid, with_memory)
    d = len(names)
    eps_sets = [float(eps)] + ([0.1 * float(eps)] if check else [])
    n_fd = 2 * d * len(eps_sets)
    i_decay = 1 + n_fd
    n = i_decay + (2 if decay else 0)

    # scale of each coordinate and the absolute steps
    loop = _Loop(controller, n, c, config)
    b = loop.b
    scale = np.ones(d)
    mem_eps = np.zeros(d, dtype=bool)
    j_modes = 18
    if not rigid:
        sh = b.deck
        eta_s = mode_scale(*sh, bridge.omega, b.body.weight)
        scale[j_modes:j_modes + n_modes] = eta_s
        scale[j_modes + n_modes:j_modes + 2 * n_modes] = eta_s * bridge.omega
    j_mem = j_modes + (0 if rigid else 2 * n_modes)
    if with_memory:
        scale[j_mem:j_mem + 8] = b.body.weight
        mem_eps[j_mem:j_mem + 8] = True

    def read(i: int) -> np.ndarray:
        x = [b.q[i, 1:], b.qd[i], b.clock[i]]
        if not rigid:
            x += [b.eta[i], b.etad[i]]
        if with_memory:
            x.append(b.obs[i, _OBS_GRF].astype(np.float64))
        return np.concatenate(x)

    def write_delta(i: int, j: int, delta: float) -> None:
        """Add ``delta`` (absolute) to coordinate j of walker i; returns nothing."""
        if j < 8:
            b.q[i, 1 + j] += delta
        elif j < 17:
            b.qd[i, j - 8] += delta
        elif j == 17:
            b.clock[i, 0] += delta
        elif not rigid and j < j_modes + n_modes:
            b.eta[i, j - j_modes] += delta
        elif not rigid and j < j_mem:
            b.etad[i, j - j_modes - n_modes] += delta
        else:
            k = _OBS_GRF.start + j - j_mem
            b.obs[i, k] = np.float32(np.float64(b.obs[i, k]) + delta)

    def steps_of(e: float) -> np.ndarray:
        return np.where(mem_eps, max(e, _MEMORY_EPS), e) * scale

    def perturb(idx: np.ndarray, deltas: list[tuple[int, np.ndarray]]) -> None:
        """Copy the reference into walkers ``idx`` and add each walker's delta vector."""
        loop.copy_reference(idx)
        for i, dv in deltas:
            for j in np.flatnonzero(dv):
                if j < j_mem or not with_memory:
                    write_delta(i, j, float(dv[j]))
        # observations of the perturbed states (observe zeroes the force memory: put it back)
        mem = b.obs[idx, _OBS_GRF].copy()
        m = np.zeros(n, dtype=bool)
        m[idx] = True
        b.observe(m)
        b.obs[idx, _OBS_GRF] = mem
        for i, dv in deltas:
            for j in np.flatnonzero(dv):
                if j >= j_mem and with_memory:
                    write_delta(i, j, float(dv[j]))

    fd_idx = np.arange(1, 1 + n_fd)
    abs_steps = [steps_of(e) for e in eps_sets]

    def fd_deltas() -> list[tuple[int, np.ndarray]]:
        out = []
        for s, st in enumerate(abs_steps):
            for j in range(d):
                for sign, off in ((1.0, 0), (-1.0, 1)):
                    dv = np.zeros(d)
                    dv[j] = sign * st[j]
                    out.append((1 + s * 2 * d + 2 * j + off, dv))
        return out

    def fd_start() -> np.ndarray:
        """2 × the step actually taken per FD pair (the float32 memory is rounded when written)."""
        return np.array([read(1 + 2 * p)[p % d] - read(2 + 2 * p)[p % d] for p in range(n_fd // 2)])

    def fd_jacobians(width: np.ndarray) -> list[np.ndarray]:
        """J per eps set, from the FD walkers' states now and their start ``width``."""
        out = []
        for s in range(len(eps_sets)):
            J = np.empty((d, d))
            for j in range(d):
                p = s * d + j
                J[:, j] = (read(1 + 2 * p) - read(2 + 2 * p)) / width[p]
            out.append(J)
        return out

    period_steps = int(round(2.0 * b.sim.plan.step_time / b.ctrl_dt))
    max_steps = 3 * period_steps
    section = (f"first control instant (ctrl_dt = {b.ctrl_dt * 1e3:.0f} ms) at which the right foot's lowest "
               f"contact point is <= {section_height * 1e3:.0f} mm above the surface, descending, after >= "
               f"{arm_time:.2f} s unloaded (20-30 ms before the right heel strike); J_k maps the state at one "
               f"reference section instant to the next")
    result: dict[str, Any] = {
        "status": "ok", "max_modulus": None, "method": "fd_product", "eps": float(eps), "n_strides": n_strides,
        "n_settle": n_settle, "section": section, "ground": "rigid" if rigid else f"compliance {c:g}",
        "compliance": c, "gait": config.gait, "controller": getattr(controller, "name", type(controller).__name__),
        "coordinates": names, "obs_memory": with_memory}
    ref = np.zeros(n, dtype=bool)
    ref[0] = True
    everyone = np.ones(n, dtype=bool)
    try:
        for _ in range(n_settle):
            loop.to_section(ref, section_height, arm_time, max_steps)
        x_ref = [read(0)]
        deltas = fd_deltas()
        if decay:
            rng = np.random.default_rng(0)
            u = rng.standard_normal(d)
            u[mem_eps] = 0.0
            dv_speed = np.zeros(d)
            dv_speed[8] = decay_delta * scale[8]
            deltas += [(i_decay, dv_speed), (i_decay + 1, decay_delta * scale * u / np.max(np.abs(u)))]
            perturb(np.arange(1, n), deltas)
        else:
            perturb(fd_idx, deltas)
        width = fd_start()
        Js: list[list[np.ndarray]] = [[] for _ in eps_sets]
        per_stride = []
        dist = [[decay_delta], [decay_delta]]
        for k in range(n_strides):
            steps = loop.to_section(everyone, section_height, arm_time, max_steps)
            x_ref.append(read(0))
            for s, J in enumerate(fd_jacobians(width)):
                Js[s].append(J)
            lam_k = np.abs(np.linalg.eigvals(Js[0][-1]))
            per_stride.append({"steps": int(steps), "max_modulus": float(lam_k.max()), "x2": float(b.q[0, 0])})
            if decay:
                for m_ in (0, 1):
                    dist[m_].append(float(np.max(np.abs(read(i_decay + m_) - x_ref[-1]) / scale)))
            if k < n_strides - 1:
                perturb(fd_idx, fd_deltas())
                width = fd_start()
    except _Fell as exc:
        result.update(status="fell", message=str(exc), time_s=time.perf_counter() - t_start)
        return result
    except _NoSection as exc:
        result.update(status="no_section", message=str(exc), time_s=time.perf_counter() - t_start)
        return result

    def product_modulus(mats: list[np.ndarray]) -> tuple[float, np.ndarray]:
        P = np.eye(d)
        for J in mats:
            P = J @ P
        lam = np.sort(np.abs(np.linalg.eigvals(P)))[::-1]
        return float(lam[0] ** (1.0 / len(mats))), lam ** (1.0 / len(mats))

    mod, lam = product_modulus(Js[0])
    chk: dict[str, Any] = {}
    if check:
        chk["max_modulus_eps_div_10"] = product_modulus(Js[1])[0]
    if decay:
        chk["decay_delta"] = float(decay_delta)
        chk["decay_distances_speed"] = dist[0]
        chk["decay_distances_random"] = dist[1]
        skip = 1 if n_strides >= 2 else 0
        for key, dd in (("decay_rate_speed", dist[0]), ("decay_rate_random", dist[1])):
            dd = np.asarray(dd)
            chk[key] = decay_rate(dd, skip=skip) if np.all(dd[skip:] > 0) and dd.size - skip >= 2 else None
    result.update(max_modulus=mod, multipliers_abs=[float(v) for v in lam[:6]], per_stride=per_stride, check=chk,
                  control_steps=int(loop.steps), time_s=time.perf_counter() - t_start)
    if _jacobians is not None:
        _jacobians.extend(Js[0])
    return result

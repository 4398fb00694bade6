"""Registration of the BridgeWalk task suite with Gymnasium (light: imports nothing heavy).

Called from ``bridgewalk_env/__init__.py``, so ``import bridgewalk_env`` and
``gym.make("bridgewalk_env:BridgeWalk-v0")`` (which imports the module before the
lookup) both find the ids. Gymnasium 1.x loads no plugin entry points.

Every id is one :class:`Task` of :data:`TASKS`: the env config overrides it passes to
``gym.make`` (``kwargs``), its time limit and its ``reward_threshold``. The table of ids
in ``docs/env.md`` is :func:`task_table` (a test holds the page to it).

``reward_threshold`` is None for every id: the return adds one ``alive`` point per step
to the progress, so a slower crossing earns more than a faster one and standing still
until the time limit earns about as much as a crossing; no return level means "solved".
Score a policy by ``info["is_success"]`` and its critical compliance (``evaluate.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

__all__ = ["register_envs", "ENV_ID", "MAX_EPISODE_STEPS", "TASKS", "Task", "task_ids", "task", "task_table",
           "ENGINEERING_F1_RANGE", "STRESS_COMPLIANCE_RANGE", "FIXED_FIRST_FREQUENCY", "POPULATION_MAX_EPISODE_STEPS",
           "LEGS_TOGETHER_MAX_EPISODE_STEPS"]

ENV_ID = "BridgeWalk-v0"
#: time limit, control steps: 30 s at ctrl_dt = 10 ms, twice the ~14.6 s planned crossing
#: (1.1 m approach + 13.2 m deck + 0.3 m margin at 1.0 m/s); tests check the slack
MAX_EPISODE_STEPS = 3000
#: the legs-together walk's time limit, derived as MAX_EPISODE_STEPS is: the same 14.6 m at
#: its planned 0.55 m / 0.9 s = 0.61 m/s take 23.9 s (2390 steps); twice that, rounded up to
#: 48 s; tests check the slack against the plan's speed
LEGS_TOGETHER_MAX_EPISODE_STEPS = 4800
#: the population id's time limit, derived the same way from its slowest walker: the
#: family's slowest planned walk is a 1.50 m pedestrian at the bottom of its paces
#: (1.68 Hz, 0.63 m/s on the knee-band family), 14.6 m in 2309 steps; twice that, rounded
#: up: 47 s. Tests check the slack against the family.
POPULATION_MAX_EPISODE_STEPS = 4700

#: f1 range of the engineering id, Hz: from the nominal 10 Hz deck down to 1.5 Hz, the
#: range real footbridges have (Setra 2006 rates vertical resonance risk negligible above
#: 5 Hz, EN 1990 A2 asks for a comfort check below 5 Hz; built footbridges rarely go below
#: about 1.5 Hz); log-uniform, so each octave gets the same share and the walking band
#: 1.6-2.4 Hz about a fifth
ENGINEERING_F1_RANGE = (1.5, 10.0)
#: compliance range of the stress id: entirely beyond the baseline's margin. Its lower end
#: must stay at or above the baseline's critical compliance in pretrained/report.json
#: (150 for the shipped gait; it moves when the gait is re-optimised: a test reads the
#: report and fails if the range has to move up); 300 is twice it and above c = 251, where
#: the baseline crossed none of 20 perturbed episodes; 1000 is the bridge model's softest deck
#: (Bridge.compliance_range of the shipped truss)
STRESS_COMPLIANCE_RANGE = (300.0, 1000.0)
#: the fixed-bridge id's first frequency, Hz: a lively real footbridge in the vertical
#: walking band (Setra's maximum-risk range 1.7-2.1 Hz), excited by the normal gait's step
#: rate 1 / 0.55 s = 1.82 Hz; about c = 25, inside the baseline's margin, so the score
#: measures what a policy does to a bridge people actually build
FIXED_FIRST_FREQUENCY = 2.0


@dataclass(frozen=True)
class Task:
    """One registered id.

    Parameters
    ----------
    id : str
        Gymnasium id (``BridgeWalk…-v0``).
    purpose : str
        One line for the table of ids.
    kwargs : mapping
        Env config overrides (``configs/env/bridgewalk.yaml`` keys) passed to ``gym.make``.
    max_episode_steps : int
        Time limit, control steps (twice the planned crossing of the id's gait).
    reward_threshold : float or None
        The return that counts as solved; None where no return level means it (module docstring).
    """

    id: str
    purpose: str
    kwargs: Mapping[str, Any] = field(default_factory=dict)
    max_episode_steps: int = MAX_EPISODE_STEPS
    reward_threshold: float | None = None


#: the new ids observe contact forces in body weights (O(1) beside the angles)
_NEW = {"force_units": "body_weight"}

TASKS: tuple[Task, ...] = (
    Task(ENV_ID, "the default task: learn to keep walking as the deck softens (unchanged since v0)"),
    Task("BridgeWalkEngineering-v0", "the footbridges engineers build: f1 from 10 Hz down to 1.5 Hz",
         {**_NEW, "randomization": {"parameter": "first_frequency", "distribution": "log_uniform",
                                    "low": ENGINEERING_F1_RANGE[0], "high": ENGINEERING_F1_RANGE[1]}}),
    Task("BridgeWalkStress-v0", "only decks beyond the baseline's margin (it crosses none of them)",
         {**_NEW, "randomization": {"parameter": "compliance", "distribution": "log_uniform",
                                    "low": STRESS_COMPLIANCE_RANGE[0], "high": STRESS_COMPLIANCE_RANGE[1]}}),
    Task("BridgeWalkFixed-v0", "evaluation on one bridge: f1 = 2 Hz in the walking band; only the start varies",
         {**_NEW, "randomization": {"parameter": "first_frequency", "distribution": "uniform",
                                    "low": FIXED_FIRST_FREQUENCY, "high": FIXED_FIRST_FREQUENCY}}),
    Task("BridgeWalkPrivileged-v0", "the default task with the deck motion and c observed (an upper bound)",
         {**_NEW, "privileged": True}),
    Task("BridgeWalkLegsTogether-v0", "the paper's legs-together step-to walk (both feet on one deck node)",
         {**_NEW, "gait": "legs-together"}, max_episode_steps=LEGS_TOGETHER_MAX_EPISODE_STEPS),
    Task("BridgeWalkPopulation-v0", "a pedestrian drawn per episode (mass, height, pace of the adult population)",
         {**_NEW, "randomization": {"population": {}}}, max_episode_steps=POPULATION_MAX_EPISODE_STEPS),
)


def task_ids() -> tuple[str, ...]:
    """The registered ids, in the order of :data:`TASKS`."""
    return tuple(t.id for t in TASKS)


def task(env_id: str) -> Task:
    """The :class:`Task` of ``env_id``; ValueError listing the ids."""
    for t in TASKS:
        if t.id == env_id:
            return t
    raise ValueError(f"unknown BridgeWalk id {env_id!r}; registered: {', '.join(task_ids())}")


def register_envs() -> None:
    """Register every id of :data:`TASKS` (entry point and vector entry point); idempotent."""
    import gymnasium as gym

    for t in TASKS:
        if t.id in gym.registry:
            continue
        gym.register(
            id=t.id,
            entry_point="bridgewalk_env.envs.bridgewalk:BridgeWalkEnv",
            vector_entry_point="bridgewalk_env.envs.vector:BridgeWalkVectorEnv",
            max_episode_steps=t.max_episode_steps,
            reward_threshold=t.reward_threshold,
            kwargs=dict(t.kwargs),
        )


def _bridge_text(r: Any) -> str:
    """The bridge draw of a RandomizationConfig in words, in c and in f1."""
    from ..bridge.compliance import nominal_bridge

    f_nominal = nominal_bridge().first_frequency  # f1 = f_nominal / sqrt(c)
    kind = r.distribution.replace("_", "-")
    if r.parameter == "compliance":
        f = (f_nominal / r.low ** 0.5, f_nominal / r.high ** 0.5)
        if r.low == r.high:
            return f"fixed: c = {r.low:.4g} (f1 = {f[0]:.4g} Hz)"
        return f"c {kind} on [{r.low:.4g}, {r.high:.4g}] (f1 {f[0]:.4g}–{f[1]:.4g} Hz)"
    c = ((f_nominal / r.high) ** 2, (f_nominal / r.low) ** 2)
    if r.low == r.high:
        return f"fixed: f1 = {r.low:.4g} Hz (c = {c[0]:.4g})"
    return f"f1 {kind} on [{r.low:.4g}, {r.high:.4g}] Hz (c {c[0]:.4g}–{c[1]:.4g})"


def task_table() -> str:
    """The Markdown table of the registered ids (``docs/env.md``), from their actual configs."""
    from . import vector_kernel as VK
    from .config import load_env_config

    rows = ["| id | gait | bridge per episode | observation | forces | action | max_episode_steps "
            "| reward_threshold | purpose |",
            "|---|---|---|---|---|---|---|---|---|"]
    for t in TASKS:
        cfg = load_env_config(**t.kwargs)
        n_obs = VK.OBS_PRIVILEGED if cfg.privileged else VK.OBS_BASE
        obs = f"{cfg.observation} {n_obs}" + (" (privileged)" if cfg.privileged else "")
        action = "residual" if cfg.residual else "full torque"
        threshold = "—" if t.reward_threshold is None else f"{t.reward_threshold:g}"
        rows.append(f"| `{t.id}` | {cfg.gait} | {_bridge_text(cfg.randomization)} | {obs} | {cfg.force_units} "
                    f"| {action} | {t.max_episode_steps} | {threshold} | {t.purpose} |")
    return "\n".join(rows)

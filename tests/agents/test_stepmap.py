"""Floquet multiplier of the env's closed loop (agents.stepmap) against the simulator's map."""

import json

import numpy as np
import pytest

from agents.baseline import BaselinePolicy
from agents.stepmap import controller_floquet
from bridgewalk_env.gait.library import load_gait

#: The simulator's map (experiments.floquet.baseline_floquet: one stride with the 1 ms
#: substep grid re-aligned at the section) gave 0.682 for the baseline before the gait
#: re-optimisation; for the re-tuned one it does not converge (SIMULATOR_MAP_OPEN) while this
#: env map gives 0.588, confirmed by eps/10 and by the decay of perturbations (slow test).
SIMULATOR_MAP_OPEN = pytest.mark.xfail(strict=True, reason=(
    "open: for the q9 normal baseline the substep-aligned stride map of sim.stride_map converges "
    "(residual 9e-11, |lambda|max 0.433) but this env map gives 0.64 (eps/10 0.64, perturbation decay "
    "0.59-0.66 per stride): the two maps of one walk disagree (docs/experiments.md)"))
#: Tolerance of the agreement with that map, once it converges. With zero residual the
#: env's loop is the simulator's, bit for bit; what differs is the map: sim.stride_map
#: differentiates one stride with the substep grid re-aligned at its section, while here
#: the walk keeps its own, drifting alignment. A broken Jacobian (a factor 2 in the step,
#: a sign, a missing coordinate) moves it by far more than 0.1.
TOL = 0.1


class _Policy:
    """A residual policy on the raw observation."""

    def __init__(self, fn, name):
        self.fn, self.name = fn, name

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.asarray(self.fn(np.asarray(obs, dtype=np.float64)), dtype=np.float32), None


def _speed_feedback(gain):
    """Ankle residual gain · (torso vx − 1 m/s) on both ankles (obs 2); with gain < 0 it feeds
    the walking speed's error back positively (the baseline's slowest mode is the speed)."""
    def fn(o):
        a = np.zeros((o.shape[0], 6))
        a[:, 2] = a[:, 5] = gain * (o[:, 2] - 1.0)
        return np.clip(a, -1.0, 1.0)
    return _Policy(fn, f"speed_feedback_{gain}")


@pytest.fixture(scope="module")
def baseline_result():
    return controller_floquet(BaselinePolicy(), n_strides=2, check=False, decay=False)




def test_baseline_map_is_computed_at_the_plans_stride(baseline_result):
    r = baseline_result
    assert r["status"] == "ok" and r["ground"] == "rigid" and r["compliance"] == 0.01
    assert len(r["coordinates"]) == 18 and not r["obs_memory"]  # the baseline reads no observation
    # the walk keeps the plan's stride (control steps of 10 ms; the phase reset lands on the
    # plan's real touchdowns, so the clock is not set back at every landing)
    planned = load_gait("normal").period / 0.01
    assert all(abs(p["steps"] - planned) <= 0.03 * planned for p in r["per_stride"]), (r["per_stride"], planned)


def test_baseline_map_is_stable(baseline_result):  # knee-band walker 0.34 (q9: 0.64; the walker with the ripple: 1.16)
    assert baseline_result["max_modulus"] < 1.0


@SIMULATOR_MAP_OPEN
@pytest.mark.slow
def test_baseline_agrees_with_the_simulator_map(baseline_result):
    from bridgewalk_env.experiments.floquet import baseline_floquet

    sim = baseline_floquet("normal", check=False)
    assert sim.residual < 1e-9
    assert abs(baseline_result["max_modulus"] - sim.max_modulus) < TOL


def test_result_is_deterministic_and_json(baseline_result):
    again = controller_floquet(BaselinePolicy(), n_strides=2, check=False, decay=False)
    assert again["max_modulus"] == baseline_result["max_modulus"]
    assert again["multipliers_abs"] == baseline_result["multipliers_abs"]
    text = json.dumps(baseline_result, allow_nan=False)
    assert json.loads(text)["max_modulus"] == baseline_result["max_modulus"]


def test_speed_feedback_moves_the_multiplier_both_ways(baseline_result):
    """An ankle residual on the speed error, one sign and the other: the map sees the controller
    through its observation. For the knee-band walker (baseline 0.34, walking 0.975 m/s) a
    negative gain contracts the map further (measured: gain -3 -> 0.30, -6 -> 0.18, -10 -> 0.09)
    and a positive one topples it (gain +1: falls within the settling strides; q9: -3 -> 0.45,
    +3 -> 1.10 against 0.64)."""
    lo = controller_floquet(_speed_feedback(-6.0), n_strides=2, check=False, decay=False)
    json.dumps(lo, allow_nan=False)
    assert lo["obs_memory"] and len(lo["coordinates"]) == 26
    assert lo["status"] == "ok"
    assert lo["max_modulus"] < baseline_result["max_modulus"] - 0.1
    hi = controller_floquet(_speed_feedback(1.0), n_strides=2, check=False, decay=False)
    assert hi["status"] == "fell" and hi["max_modulus"] is None


def test_a_falling_controller_is_reported():
    push = np.array([0, -1, 0, 0, -1, 0], dtype=np.float32)  # full knee-flexion residual: falls within ~2.5 s
    r = controller_floquet(_Policy(lambda o: np.tile(push, (o.shape[0], 1)), "push"), n_strides=1, n_settle=2,
                           check=False, decay=False)
    assert r["status"] == "fell" and r["max_modulus"] is None and "fell" in r["message"]
    json.dumps(r, allow_nan=False)


def test_bad_arguments():
    with pytest.raises(ValueError, match="n_strides"):
        controller_floquet(n_strides=0)
    with pytest.raises(ValueError, match="eps"):
        controller_floquet(eps=-1.0)
    with pytest.raises(ValueError, match="compliance"):
        controller_floquet(compliance=0.0)


@pytest.mark.slow
def test_live_baseline_floquet_and_eps_check():
    """eps and eps/10 agree, and two perturbed walkers decay at the same rate per stride."""
    r = controller_floquet(n_strides=12)  # paper foot: 0.588, eps/10 0.588, decay 0.595 (speed), 0.585 (random); heel pad q7 1.158, q9 0.64
    assert r["max_modulus"] < 1.0
    assert r["check"]["max_modulus_eps_div_10"] == pytest.approx(r["max_modulus"], abs=0.01)
    # the decay of two walkers over 12 strides is a noisier estimate of the same rate
    assert r["check"]["decay_rate_speed"] == pytest.approx(r["max_modulus"], abs=0.1)
    assert r["check"]["decay_rate_random"] == pytest.approx(r["max_modulus"], abs=0.1)



"""BridgeWalk-v0: registration, checkers, spaces, actions, options, docstring tables."""

import os
import re
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

import bridgewalk_env  # noqa: F401  (registers BridgeWalk-v0)
from bridgewalk_env.envs import MAX_EPISODE_STEPS, register_envs
from bridgewalk_env.envs.batch import OBS_NAMES, PEDESTRIAN_NAMES, PRIVILEGED_NAMES
from bridgewalk_env.envs.bridgewalk import BridgeWalkEnv
from bridgewalk_env.envs.config import load_env_config
from bridgewalk_env.config import ConfigError


@pytest.fixture(scope="module")
def env():
    e = gym.make("BridgeWalk-v0")
    yield e
    e.close()


def test_gymnasium_check_env_passes_without_warnings(checker_warnings):
    from gymnasium.utils.env_checker import check_env

    e = gym.make("BridgeWalk-v0").unwrapped  # with a spec: the checker also tries the render modes
    assert checker_warnings(check_env, e) == []


def test_sb3_check_env_passes_without_warnings(checker_warnings):
    from stable_baselines3.common.env_checker import check_env

    e = BridgeWalkEnv(privileged=True)
    assert checker_warnings(check_env, e) == []


def test_registration_is_idempotent_and_has_both_entry_points():
    register_envs()
    register_envs()
    spec = gym.spec("BridgeWalk-v0")
    assert spec.max_episode_steps == MAX_EPISODE_STEPS
    assert spec.vector_entry_point.endswith("BridgeWalkVectorEnv")


def test_make_with_module_prefix_needs_no_import():
    code = ("import gymnasium as gym; e = gym.make('bridgewalk_env:BridgeWalk-v0'); "
            "o, _ = e.reset(seed=0); print(o.shape[0])")
    env_vars = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env_vars)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[-1] == "39"


def test_import_of_package_stays_light():
    code = "import sys, bridgewalk_env; print('numba' in sys.modules, 'bridgewalk_env.envs.bridgewalk' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["False", "False"]


def test_time_limit_has_slack_over_the_planned_crossing(env):
    b = env.unwrapped.batch
    assert 1400 < b.planned_crossing_steps < 1600
    assert MAX_EPISODE_STEPS >= 2 * b.planned_crossing_steps


def test_spaces_and_metadata(env):
    u = env.unwrapped
    assert env.action_space == gym.spaces.Box(-1, 1, (6,), np.float32)
    assert env.observation_space.shape == (39,) and env.observation_space.dtype == np.float32
    assert u.metadata["render_fps"] == 100 == round(1 / u.dt)
    assert sum(u.observation_structure.values()) == 39
    np.testing.assert_allclose(u.residual_limit, [75, 75, 60, 75, 75, 60])
    p = BridgeWalkEnv(privileged=True)
    assert p.observation_space.shape == (44,) and p.observation_structure["bridge"] == 5
    obs, info = p.reset(seed=0, options={"compliance": 3.0})
    assert obs[-1] == np.float32(3.0)


@pytest.mark.parametrize("bad", [[np.nan, 0, 0, 0, 0, 0], [0, 0, np.inf, 0, 0, 0], [0.0] * 5])
def test_bad_actions_raise_value_error(env, bad):
    env.reset(seed=0)
    with pytest.raises(ValueError):
        env.unwrapped.step(np.array(bad))


def test_out_of_range_actions_are_clipped():
    a, b = BridgeWalkEnv(), BridgeWalkEnv()
    a.reset(seed=5)
    b.reset(seed=5)
    big = np.array([5.0, -3.0, 1.0, -1.0, 2.0, 0.5])
    for _ in range(5):
        ra = a.step(big)
        rb = b.step(np.clip(big, -1, 1))
        np.testing.assert_array_equal(ra[0], rb[0])
        assert ra[1] == rb[1] and ra[4] == rb[4]


def test_reset_options_fix_the_bridge(env):
    _, info = env.reset(seed=1, options={"compliance": 9.0})
    assert info["compliance"] == pytest.approx(9.0)
    assert info["first_frequency"] == pytest.approx(10.094263 / 3.0, rel=1e-5)
    _, info = env.reset(options={"first_frequency": 4.0})
    assert info["first_frequency"] == pytest.approx(4.0)
    step_info = env.step(np.zeros(6, np.float32))[4]
    assert step_info["first_frequency"] == pytest.approx(4.0)
    for bad in ({"stiffness": 2.0}, {"compliance": -1.0}, {"compliance": 2.0, "first_frequency": 3.0}):
        with pytest.raises(ValueError):
            env.reset(options=bad)


def test_an_override_leaves_the_random_stream_unchanged():
    a, b = BridgeWalkEnv(), BridgeWalkEnv()
    a.reset(seed=11, options={"compliance": 2.0})
    b.reset(seed=11)
    _, ia = a.reset()
    _, ib = b.reset()
    assert ia == ib


def test_default_draw_is_log_uniform_over_the_configured_range():
    e = BridgeWalkEnv()
    rnd = load_env_config().randomization
    c = np.array([e.reset(seed=s)[1]["compliance"] for s in range(300)])
    assert c.min() >= rnd.low and c.max() <= rnd.high
    # log-uniform: log c uniform on [log low, log high] -> about half the draws below the geometric mean
    assert 0.4 < np.mean(c < np.sqrt(rnd.low * rnd.high)) < 0.6
    f = BridgeWalkEnv(randomization={"parameter": "first_frequency", "distribution": "uniform", "low": 3.0,
                                     "high": 5.0})
    ff = np.array([f.reset(seed=s)[1]["first_frequency"] for s in range(50)])
    assert ff.min() >= 3.0 - 1e-9 and ff.max() <= 5.0 + 1e-9 and ff.std() > 0.3


def test_config_is_validated():
    # the default range must run well beyond the baseline's critical compliance (evaluate.py's
    # pretrained/report.json: >= 90 % of 20 perturbed crossings), so that part of it is one the
    # baseline cannot walk
    import json
    from pathlib import Path

    report = json.loads((Path(__file__).resolve().parents[2] / "pretrained" / "report.json").read_text())
    assert load_env_config().randomization.high >= 2 * report["controllers"]["baseline"]["critical_compliance"]
    with pytest.raises(ConfigError, match="env.rewards"):
        load_env_config(rewards={})
    with pytest.raises(ConfigError, match="high"):
        load_env_config(randomization={"low": 4.0, "high": 2.0})
    with pytest.raises(ConfigError, match="residual_fraction"):
        load_env_config(residual_fraction=[0.3] * 5)


@pytest.mark.parametrize("kw, match", [
    ({"high": 3000.0}, r"randomization.high \(compliance\).*\[0.01, 1000"),
    ({"low": 0.001}, r"randomization.low \(compliance\)"),
    ({"parameter": "first_frequency", "low": 0.1, "high": 5.0}, r"randomization.low \(first_frequency\)"),
])
def test_randomization_outside_the_bridge_model_is_refused(kw, match):
    with pytest.raises(ConfigError, match=match):
        load_env_config(randomization=kw)


@pytest.mark.parametrize("options, match", [({"compliance": 5000.0}, r"options\['compliance'\].*1000"),
                                            ({"compliance": 0.0}, r"options\['compliance'\]"),
                                            ({"first_frequency": 500.0}, r"options\['first_frequency'\]")])
def test_reset_options_outside_the_bridge_model_are_refused(options, match):
    e = BridgeWalkEnv()
    with pytest.raises(ValueError, match=match):
        e.reset(seed=0, options=options)


def test_stepping_a_terminated_episode_raises():
    e = BridgeWalkEnv()
    e.reset(seed=0)
    b = e.batch
    b.q[0, 0] = b.success_x + 1.0  # past the line: the next step completes the crossing
    *_, terminated, truncated, info = e.step(np.zeros(6))
    assert terminated and not truncated and info["is_success"]
    with pytest.raises(RuntimeError):
        e.step(np.zeros(6))


def _doc_table_names(doc: str) -> list[str]:
    rows = re.findall(r"^\s*\|\s*(\d+)\s*\|(.*)\|\s*$", doc, flags=re.M)
    return [(int(num), [c.strip() for c in rest.split("|")]) for num, rest in rows]


def test_docstring_tables_match_the_code():
    rows = _doc_table_names(BridgeWalkEnv.__doc__)
    actions = [cells for num, cells in rows if "residual torque" in cells[0]]
    assert [c[3] for c in actions] == ["hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]
    obs = [(num, cells) for num, cells in rows if "residual torque" not in cells[0]]
    names = OBS_NAMES + PRIVILEGED_NAMES + PEDESTRIAN_NAMES
    assert [num for num, _ in obs] == list(range(len(names)))
    assert [(c[3], c[4]) for _, c in obs] == list(names)

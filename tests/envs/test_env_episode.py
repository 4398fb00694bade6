"""BridgeWalk-v0: determinism, pickling, the baseline under zero residual, reward bookkeeping."""

import pickle

import numpy as np
import pytest

from bridgewalk_env.envs import vector_kernel as VK
from bridgewalk_env.envs.bridgewalk import BridgeWalkEnv
from bridgewalk_env.sim.simulator import WalkSimulator


def _rollout(env, seed, n, action_seed=0):
    rng = np.random.default_rng(action_seed)
    out = [env.reset(seed=seed)]
    for _ in range(n):
        step = env.step(rng.uniform(-1, 1, 6).astype(np.float32))
        out.append(step)
        if step[2] or step[3]:
            out.append(env.reset())
    return out


def _assert_same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert len(x) == len(y)
        for u, v in zip(x, y):
            if isinstance(u, np.ndarray):
                np.testing.assert_array_equal(u, v)
            else:
                assert u == v


def test_same_seed_gives_identical_rollouts():
    _assert_same(_rollout(BridgeWalkEnv(), 7, 200), _rollout(BridgeWalkEnv(), 7, 200))


def test_reset_with_seed_then_reset_is_deterministic():
    a, b = BridgeWalkEnv(), BridgeWalkEnv()
    first = [a.reset(seed=3), a.reset(), a.reset()]
    second = [b.reset(seed=3), b.reset(), b.reset()]
    _assert_same(first, second)
    assert first[1][1]["compliance"] != first[2][1]["compliance"]
    assert not np.array_equal(first[0][0], first[1][0])  # the perturbation differs per episode


def test_env_pickles_and_continues_identically():
    env = BridgeWalkEnv()
    env.reset(seed=2)
    for _ in range(20):
        env.step(np.full(6, 0.1, np.float32))
    clone = pickle.loads(pickle.dumps(env))
    for _ in range(30):
        a, b = env.step(np.full(6, -0.1, np.float32)), clone.step(np.full(6, -0.1, np.float32))
        np.testing.assert_array_equal(a[0], b[0])
        assert a[1:] == b[1:]


@pytest.mark.parametrize("compliance", [1.0, 8.0])
def test_zero_residual_reproduces_the_baseline_simulator(compliance):
    env = BridgeWalkEnv(perturb=False)
    env.reset(seed=0, options={"compliance": compliance})
    sim = WalkSimulator("normal", bridge=env.batch.bridge.with_compliance(compliance))
    sim.reset()
    np.testing.assert_array_equal(env.q, sim.q)
    for k in range(300):
        walking = sim.step()
        _, _, terminated, _, info = env.step(np.zeros(6, np.float32))
        np.testing.assert_array_equal(env.q, sim.q)
        np.testing.assert_array_equal(env.qd, sim.qd)
        np.testing.assert_array_equal(env.batch.eta[0], sim.eta)
        np.testing.assert_array_equal(env.batch.grf[0], sim.grf)
        assert terminated == (not walking)
        if terminated:
            assert info["fell"]
            break


def test_perturbed_start_is_the_simulators_seeded_start():
    env = BridgeWalkEnv()
    env.reset(seed=4)
    sim = env.sim
    assert env.q[0] == sim.start_x
    q0, _ = sim.initial_state()
    dev = np.degrees(np.abs(env.q[3:] - q0[3:]))
    assert 0 < dev.max() <= 2.0


def test_reward_is_the_sum_of_its_terms_and_alive_is_zero_on_terminal_steps():
    """Random residuals at c = 12 for 1700 steps: the knee-band baseline walks through them and
    crosses (terminal with success at step 1601; the baseline before fell within 1500 steps)."""
    env = BridgeWalkEnv()
    env.reset(seed=9, options={"compliance": 12.0})
    rng = np.random.default_rng(1)
    terminal = 0
    for _ in range(1700):
        _, reward, terminated, _, info = env.step(rng.uniform(-1, 1, 6).astype(np.float32))
        terms = [info[f"reward_{n}"] for n in VK.TERMS]
        assert reward == pytest.approx(sum(terms), rel=0, abs=1e-12)
        assert info["reward_effort"] <= 0 and info["reward_upright"] <= 0 and info["reward_tracking"] <= 0
        assert info["reward_alive"] == (0.0 if terminated else 1.0)
        assert info["reward_success"] == (50.0 if info["is_success"] else 0.0)
        if terminated:
            terminal += 1
            env.reset()
    assert terminal >= 1


def test_completed_crossing_is_a_success_without_alive_bonus():
    env = BridgeWalkEnv()
    env.reset(seed=0)
    env.batch.q[0, 0] = env.batch.success_x + 0.5
    _, reward, terminated, truncated, info = env.step(np.zeros(6))
    assert terminated and not truncated
    assert info["is_success"] is True and info["fell"] is False
    assert info["reward_alive"] == 0.0 and info["reward_success"] == 50.0


def test_progress_is_normalised_by_the_planned_speed_and_capped():
    env = BridgeWalkEnv()
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.zeros(6))
    speed = env.batch.speed
    assert info["reward_progress"] == pytest.approx(min(info["x_velocity"] / speed, 1.5))
    env.batch.qd[0, 0] += 5.0  # a lunge: far beyond the planned speed
    _, _, _, _, info = env.step(np.zeros(6))
    assert info["reward_progress"] == pytest.approx(1.5)


def test_non_finite_physics_ends_the_episode_with_a_finite_observation():
    env = BridgeWalkEnv()
    obs0, _ = env.reset(seed=0)
    q_before = env.q.copy()
    env.batch.qd[0, 3] = 1e300  # the next substep overflows
    obs, reward, terminated, truncated, info = env.step(np.zeros(6))
    assert terminated and info["fell"] and not info["is_success"]
    assert env.batch.status[0] == VK.NON_FINITE
    np.testing.assert_array_equal(obs, obs0)
    np.testing.assert_array_equal(env.q, q_before)
    assert np.isfinite(reward) and info["reward_alive"] == 0.0

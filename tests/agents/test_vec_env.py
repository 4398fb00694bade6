"""The SB3 adapter of the native vector env against SB3's own DummyVecEnv of gym.make envs."""

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv

import bridgewalk_env  # noqa: F401
from agents.vec_env import BridgeWalkVecEnv


def test_matches_dummy_vec_env_through_resets():
    n, steps = 3, 300
    ours = BridgeWalkVecEnv(n)
    ref = DummyVecEnv([lambda: gym.make("BridgeWalk-v0") for _ in range(n)])
    ours.seed(7)
    ref.seed(7)
    o1, o2 = ours.reset(), ref.reset()
    np.testing.assert_array_equal(o1, o2)
    rng = np.random.default_rng(0)
    n_done = 0
    for _ in range(steps):
        a = rng.uniform(-1, 1, (n, 6)).astype(np.float32)
        a[:, [0, 3]] = -1.0  # hips driven to extend, knees to flex: walkers fall within ~2-2.5 s, envs reset
        a[:, [1, 4]] = -1.0
        o1, r1, d1, i1 = ours.step(a)
        o2, r2, d2, i2 = ref.step(a)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_allclose(r1, r2, rtol=1e-6)
        np.testing.assert_array_equal(d1, d2)
        for k in range(n):
            if d1[k]:
                n_done += 1
                np.testing.assert_array_equal(i1[k]["terminal_observation"], i2[k]["terminal_observation"])
                assert i1[k]["TimeLimit.truncated"] == i2[k]["TimeLimit.truncated"]
                assert i1[k]["is_success"] == i2[k]["is_success"]
            assert i1[k]["compliance"] == i2[k]["compliance"]
    assert n_done >= 2  # the comparison went through autoresets


def test_per_env_options_fix_the_compliance():
    venv = BridgeWalkVecEnv(2)
    venv.seed(0)
    venv.set_options([{"compliance": 3.0}, {"compliance": 40.0}])
    venv.reset()
    np.testing.assert_allclose(venv.batch.compliance, [3.0, 40.0])
    assert [i["compliance"] for i in venv.reset_infos] == [3.0, 40.0]

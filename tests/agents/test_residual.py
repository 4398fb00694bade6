"""agents.residual_start: the residual-friendly start from plain stable-baselines3 code."""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import A2C, PPO, SAC, TD3

import bridgewalk_env  # noqa: F401  (registers the suite)
from agents import residual_start
from agents.factory import load_hyperparams
from agents.residual import shipped_log_std_init


def _obs(space, n=6, seed=1):
    """A batch of n random, large observations of ``space`` (Box or Dict)."""
    rng = np.random.default_rng(seed)
    if isinstance(space, gym.spaces.Dict):
        return {k: (3 * rng.normal(size=(n,) + s.shape)).astype(np.float32) for k, s in space.spaces.items()}
    return (3 * rng.normal(size=(n,) + space.shape)).astype(np.float32)


def _std(model, obs):
    dist = model.policy.get_distribution(model.policy.obs_to_tensor(obs)[0]).distribution
    return dist.stddev.detach().numpy()


@pytest.fixture(scope="module")
def env():
    e = gym.make("BridgeWalkEngineering-v0")
    yield e
    e.close()


def test_plain_ppo_starts_at_the_baseline_with_a_small_spread(env):
    model = PPO("MlpPolicy", env, seed=0, device="cpu")
    obs = _obs(env.observation_space)
    before, _ = model.predict(obs, deterministic=True)
    assert np.abs(before).max() > 1e-3  # SB3's own start is not the baseline
    assert np.allclose(_std(model, obs), 1.0)  # and explores with sigma = 1
    assert residual_start(model) is model
    after, _ = model.predict(obs, deterministic=True)
    np.testing.assert_array_equal(after, 0.0)  # zero mean action: the baseline
    shipped = load_hyperparams("ppo")["policy_kwargs"]["log_std_init"]
    np.testing.assert_allclose(_std(model, obs), np.exp(shipped), rtol=1e-6)


def test_a_given_spread_and_none_keeps_sb3s(env):
    model = residual_start(PPO("MlpPolicy", env, seed=0, device="cpu"), log_std_init=-3.0)
    np.testing.assert_allclose(_std(model, _obs(env.observation_space)), np.exp(-3.0), rtol=1e-6)
    model = residual_start(PPO("MlpPolicy", env, seed=0, device="cpu", policy_kwargs={"log_std_init": -0.5}),
                           log_std_init=None)
    np.testing.assert_allclose(_std(model, _obs(env.observation_space)), np.exp(-0.5), rtol=1e-6)


def test_dict_observations_with_multi_input_policy():
    env = gym.make("BridgeWalkFixed-v0", observation="dict")
    model = residual_start(PPO("MultiInputPolicy", env, seed=0, device="cpu", n_steps=64, batch_size=64))
    a, _ = model.predict(_obs(env.observation_space), deterministic=True)
    np.testing.assert_array_equal(a, 0.0)


def test_sac_and_td3_start_at_zero(env):
    obs = _obs(env.observation_space)
    sac = residual_start(SAC("MlpPolicy", env, seed=0, device="cpu", buffer_size=1000))
    np.testing.assert_array_equal(sac.predict(obs, deterministic=True)[0], 0.0)
    np.testing.assert_allclose(sac.actor.log_std.bias.detach().numpy(), shipped_log_std_init("sac"))
    td3 = residual_start(TD3("MlpPolicy", env, seed=0, device="cpu", buffer_size=1000))
    np.testing.assert_array_equal(td3.predict(obs, deterministic=True)[0], 0.0)
    for p, q in zip(td3.actor.parameters(), td3.actor_target.parameters()):
        np.testing.assert_array_equal(p.detach().numpy(), q.detach().numpy())


def test_refusals_name_the_problem(env):
    with pytest.raises(ValueError, match="PPO, SAC and TD3.*A2C"):
        residual_start(A2C("MlpPolicy", env, device="cpu"))
    ppo = PPO("MlpPolicy", env, device="cpu")
    with pytest.raises(ValueError, match="log_std_init"):
        residual_start(ppo, log_std_init=float("nan"))
    with pytest.raises(ValueError, match="log_std_init"):
        residual_start(ppo, log_std_init="small")
    with pytest.raises(ValueError, match="TD3"):
        residual_start(TD3("MlpPolicy", env, device="cpu", buffer_size=1000), log_std_init=-2.0)
    with pytest.raises(ValueError, match="ppo, sac, td3"):
        shipped_log_std_init("dqn")

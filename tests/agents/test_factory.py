"""Hyperparameter files, overrides and the residual-friendly start."""

import numpy as np
import pytest

from agents.factory import ALGOS, apply_overrides, load_hyperparams, make_model, make_vec_env, parse_overrides


@pytest.mark.parametrize("algo", ALGOS)
def test_shipped_configs_load(algo):
    hp = load_hyperparams(algo)
    assert hp["n_envs"] >= 1 and float(hp["n_timesteps"]) >= 1


def test_unknown_algorithm_lists_the_choices():
    with pytest.raises(ValueError, match="ppo, sac, td3"):
        load_hyperparams("dqn")


def test_unknown_key_lists_the_valid_ones():
    hp = load_hyperparams("ppo")
    with pytest.raises(ValueError, match=r"n_stpes.*valid:.*n_steps"):
        apply_overrides("ppo", hp, {"n_stpes": 12})
    with pytest.raises(ValueError, match="activation_fn"):
        apply_overrides("ppo", hp, {"policy_kwargs.activation_fn": "__import__('os')"})


def test_overrides_are_yaml_never_code():
    out = parse_overrides(["n_steps=512", "policy_kwargs.log_std_init=-2", "x=__import__('os').system('false')",
                           "eval.compliances=[1, 2.5]"])
    assert out == {"n_steps": 512, "policy_kwargs.log_std_init": -2, "x": "__import__('os').system('false')",
                   "eval.compliances": [1, 2.5]}
    hp = apply_overrides("ppo", load_hyperparams("ppo"), {"policy_kwargs.log_std_init": -2.5, "n_steps": 64})
    assert hp["policy_kwargs"]["log_std_init"] == -2.5 and hp["n_steps"] == 64
    assert hp["policy_kwargs"]["net_arch"]  # siblings kept
    with pytest.raises(ValueError, match="key=value"):
        parse_overrides(["n_steps"])


@pytest.mark.parametrize("algo", ALGOS)
def test_untrained_agent_is_the_baseline(algo):
    """Zero-initialised output layer: the deterministic action is exactly zero for any observation."""
    hp = load_hyperparams(algo)
    env = make_vec_env(2, 0, normalize=hp["normalize"], gamma=hp["gamma"])
    model = make_model(algo, env, {**hp, "learning_starts": 10, "buffer_size": 1000} if algo != "ppo" else hp, 0)
    obs = np.random.default_rng(1).normal(size=(5, env.observation_space.shape[0])).astype(np.float32) * 3
    a, _ = model.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a, 0.0)
    if algo == "ppo":  # and the exploration spread is the configured one
        std = model.policy.get_distribution(model.policy.obs_to_tensor(obs)[0]).distribution.stddev
        np.testing.assert_allclose(std.detach().numpy(), np.exp(hp["policy_kwargs"]["log_std_init"]), rtol=1e-6)

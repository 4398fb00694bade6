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


@pytest.mark.parametrize("override, name", [
    ({"n_envs": "abc"}, "n_envs"), ({"n_timesteps": float("inf")}, "n_timesteps"),
    ({"checkpoint_freq": 0}, "checkpoint_freq"), ({"eval.freq": 0}, "eval.freq"),
    ({"eval.n_episodes": 2.5}, "eval.n_episodes"), ({"eval.compliances": [0.0]}, "eval.compliances"),
    ({"eval.compliances": [1.0, 5000.0]}, "eval.compliances"), ({"eval.compliances": 5}, "eval.compliances"),
    ({"normalize.clip_obs": "abc"}, "normalize.clip_obs"), ({"normalize.norm_obs": "yes"}, "normalize.norm_obs"),
    ({"policy_kwargs": 3}, "policy_kwargs")])
def test_bad_training_values_are_refused_naming_the_key(override, name):
    """Refused when the run is set up, not with a traceback minutes into it (eval.freq=0
    divided by zero, a compliance of 0 failed at the first evaluation)."""
    with pytest.raises(ValueError, match=name.replace(".", r"\.")):
        apply_overrides("ppo", load_hyperparams("ppo"), override)


def test_counts_may_be_yaml_floats():
    hp = apply_overrides("ppo", load_hyperparams("ppo"), {"n_timesteps": "1.5e6", "eval.freq": 1e5})
    assert hp["n_timesteps"] == "1.5e6" and hp["eval"]["freq"] == 1e5

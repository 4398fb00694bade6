"""Episodes of the evaluation engine equal the env's episodes; the baseline policy is zero residual."""

import gymnasium as gym
import numpy as np

import bridgewalk_env  # noqa: F401
from agents.baseline import BaselinePolicy
from agents.evaluation import run_episodes, summarise_compliance


def test_baseline_policy_answers_zero():
    a, state = BaselinePolicy().predict(np.ones((4, 39)))
    assert a.shape == (4, 6) and not a.any() and state is None
    assert BaselinePolicy().predict(np.ones(39))[0].shape == (6,)


class _Constant:
    def __init__(self, a):
        self.a = np.asarray(a, dtype=np.float32)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.tile(self.a, (obs.shape[0], 1)), None


def _gym_episode(c, seed, action, max_steps):
    env = gym.make("BridgeWalk-v0")
    env.reset(seed=seed, options={"compliance": c})
    x0 = env.unwrapped.batch.q[0, 0]
    for k in range(1, max_steps + 1):
        _, _, term, trunc, info = env.step(action)
        if term or trunc:
            break
    return k, info, env.unwrapped.batch.q[0, 0] - x0


def test_episode_equals_the_gym_episode():
    """Episode (c, s) of the batch engine is env.reset(seed=s, options={'compliance': c}) step for step."""
    action = np.array([-1, -1, 0, -1, -1, 0], dtype=np.float32)  # hips extend, knees flex: falls within ~2.2 s
    res = run_episodes(_Constant(action), [2.0, 30.0], 2, seed=123, max_episode_steps=400, with_mos=False)
    assert [(r.compliance, r.seed) for r in res] == [(2.0, 123), (2.0, 124), (30.0, 123), (30.0, 124)]
    for r in res:
        k, info, dist = _gym_episode(r.compliance, r.seed, action, 400)
        assert r.steps == k
        assert r.fell == info["fell"] and r.success == info["is_success"]
        assert r.distance == dist
        assert r.mean_abs_action == np.abs(action).mean()
    assert all(r.fell for r in res)


def test_baseline_evaluates_with_zero_residual():
    res = run_episodes(BaselinePolicy(), [1.0], 2, max_episode_steps=300, with_mos=False)
    assert all(r.mean_abs_action == 0.0 and not r.fell for r in res)
    s = summarise_compliance(res)
    assert s["episodes"] == 2 and s["fall_rate"] == 0.0
    assert s["peak_deck_acceleration_median"] > 0.0  # the 10 Hz deck responds to the footfalls


def _random_weights(model, seed):
    import torch

    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for p in model.policy.parameters():
            p.copy_(0.3 * torch.randn(p.shape, generator=g))


import pytest  # noqa: E402


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_learned_controller_short_path_is_sb3_predict(algo):
    """LearnedController.predict's short path (policy._predict under no_grad, then SB3's
    clip / unscale) gives model.predict's actions to the last bit, for every algorithm,
    batch size and a policy left in training mode (as during training's evaluations)."""
    import gymnasium as gym

    from agents.evaluation import LearnedController
    from agents.factory import algo_class

    env = gym.make("BridgeWalk-v0")
    kwargs = {"n_steps": 64, "batch_size": 32} if algo == "ppo" else {"buffer_size": 100, "learning_starts": 10}
    model = algo_class(algo)("MlpPolicy", env, seed=0, device="cpu", **kwargs)
    _random_weights(model, 1)  # actions well outside [-1, 1] before the clip / squash
    model.policy.set_training_mode(True)
    rng = np.random.default_rng(0)
    for n in (1, 7, 420):
        obs = rng.normal(0.0, 3.0, (n, 39)).astype(np.float32)
        fast, _ = LearnedController(model).predict(obs)
        ref, _ = model.predict(obs, deterministic=True)
        assert fast.dtype == ref.dtype and fast.shape == ref.shape == (n, 6)
        assert np.array_equal(fast, ref)
        assert np.abs(ref).max() == 1.0  # the clip / squash was exercised

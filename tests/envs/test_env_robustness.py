"""Random actions across the compliance range: no exception, nothing non-finite."""

import numpy as np

from bridgewalk_env.envs.bridgewalk import BridgeWalkEnv


def _hammer(n_steps: int, seed: int) -> dict:
    env = BridgeWalkEnv(privileged=True)  # the default compliance range, c in [1, 1000]
    rng = np.random.default_rng(seed)
    obs, info = env.reset(seed=seed)
    episodes, successes, compliances = 1, 0, [info["compliance"]]
    t = 0
    for _ in range(n_steps):
        # bursts of extreme actions (beyond the box: clipped) among uniform ones
        scale = 3.0 if rng.random() < 0.1 else 1.0
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-scale, scale, 6).astype(np.float32))
        t += 1
        assert np.isfinite(obs).all() and np.isfinite(reward)
        assert env.observation_space.contains(obs)
        if terminated or truncated or t >= 3000:
            successes += info["is_success"]
            obs, info = env.reset()
            compliances.append(info["compliance"])
            assert np.isfinite(obs).all()
            episodes += 1
            t = 0
    return {"episodes": episodes, "compliance": np.array(compliances)}


def test_random_actions_fast():
    out = _hammer(3_500, seed=0)  # > one 3000-step episode: at least one reset
    assert out["episodes"] >= 2


def test_random_actions_1e5_steps():
    """~15 s since the kernel work of issue 6 (it was marked slow before)."""
    out = _hammer(100_000, seed=1)
    c = out["compliance"]
    assert c.min() < 3.0 and c.max() > 300.0  # the range was visited from stiff to very soft

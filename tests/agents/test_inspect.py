"""Recorded episodes for looking at what a residual does."""

import numpy as np

from agents.baseline import BaselinePolicy
from agents.evaluation import run_episodes
from agents.inspect import plot_residuals, record_episode


class _Falls:
    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.tile(np.array([-1, 0.2, 0, -1, 0.2, 0], dtype=np.float32), (obs.shape[0], 1)), None


def test_recorded_episode_is_the_evaluated_episode(tmp_path):
    rec = record_episode(_Falls(), 30.0, seed=124)
    (ev,) = run_episodes(_Falls(), [30.0], 1, seed=124, with_mos=False)
    assert rec["status"] == "fell" and ev.fell
    assert len(rec["t"]) == ev.steps
    assert rec["q"][-1, 0] - rec["q"][0, 0] < ev.distance  # q is recorded after each step
    np.testing.assert_allclose(rec["residual"], rec["action"] * np.array([75, 75, 60, 75, 75, 60]))
    base = record_episode(BaselinePolicy(), 1.0, seed=124, max_steps=120)
    assert base["status"] == "running" and not base["residual"].any() and np.abs(base["u"]).max() > 10
    assert ((0 <= base["phase"]) & (base["phase"] < 1)).all()
    plot_residuals(tmp_path / "r.png", {"baseline": base, "falls": rec})
    assert (tmp_path / "r.png").stat().st_size > 10_000

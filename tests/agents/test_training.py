"""Run directories and resume, in process (train.py's subprocess tests: test_train_cli.py)."""

import numpy as np
import pytest

from agents.training import TrainArgs, resume, train
from agents.vec_env import BridgeWalkVecEnv

TINY = {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "eval.compliances": [], "checkpoint_freq": 128}


@pytest.fixture
def run(tmp_path):
    return train(TrainArgs(algo="ppo", total_timesteps=256, n_envs=2, log_dir=str(tmp_path), overrides=TINY))


def test_resume_refuses_a_complete_run(run):
    before = (run / "model.zip").read_bytes()
    with pytest.raises(ValueError, match="complete"):
        resume(run)
    assert (run / "model.zip").read_bytes() == before  # the final model is not trained again


def test_resumed_run_starts_from_reset_seeded_walkers(run, monkeypatch):
    """The checkpoint holds the killed run's last observation: the new env must be reset
    (its walkers drawn from the seeded compliance distribution), not stepped from the
    batch's default start (every walker at c = 1) with that stale observation. (SB3's
    ``load(env=...)`` drops it with its default ``force_reset=True``; this keeps it so.)"""
    (run / "model.zip").unlink()  # as if killed after the checkpoint at 128 steps
    for f in (run / "checkpoints").glob("*_256_steps.*"):
        f.unlink()
    first = []
    step_wait = BridgeWalkVecEnv.step_wait

    def spy(self):
        if not first:
            first.append(self.batch.compliance.copy())
        return step_wait(self)

    monkeypatch.setattr(BridgeWalkVecEnv, "step_wait", spy)
    resume(run)
    assert (run / "model.zip").is_file()
    (c,) = first
    assert not np.any(c == 1.0) and c[0] != c[1]


@pytest.mark.parametrize("override", [{"env_kwargs.foo": 1}, {"eval.freq": 0}])
def test_refused_settings_leave_no_run_directory(tmp_path, override):
    with pytest.raises(ValueError):
        train(TrainArgs(algo="ppo", total_timesteps=64, n_envs=1, log_dir=str(tmp_path), overrides=override))
    assert not any(tmp_path.iterdir())

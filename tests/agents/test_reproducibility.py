"""Same machine, same thread count: a seeded run repeats bit for bit; the evaluation does not
depend on how it is spread over processes or torch threads."""

import numpy as np
import pytest
import torch

from pathlib import Path

from agents.training import TrainArgs, train

MODEL = str(Path(__file__).resolve().parents[2] / "pretrained" / "ppo_s0" / "best_model.zip")

TINY = {"n_steps": 64, "batch_size": 64, "n_epochs": 2, "eval": {"compliances": []}, "checkpoint_freq": 10_000}


def _params(run_dir):
    from stable_baselines3 import PPO
    import pickle

    model = PPO.load(run_dir / "model.zip", device="cpu")
    with open(run_dir / "vecnormalize.pkl", "rb") as f:
        vn = pickle.load(f)
    return {k: v.numpy() for k, v in model.policy.state_dict().items()}, vn.obs_rms.mean, vn.obs_rms.var


def test_a_seeded_run_repeats_every_parameter(tmp_path):
    runs = [train(TrainArgs(algo="ppo", total_timesteps=256, n_envs=2, seed=3, log_dir=str(tmp_path / f"r{k}"),
                            overrides=dict(TINY)), run_dir=tmp_path / f"r{k}" / "ppo_s3") for k in range(2)]
    (p0, m0, v0), (p1, m1, v1) = (_params(r) for r in runs)
    assert p0.keys() == p1.keys()
    for k in p0:
        np.testing.assert_array_equal(p0[k], p1[k], err_msg=k)
    np.testing.assert_array_equal(m0, m1)
    np.testing.assert_array_equal(v0, v1)
    # and the training moved them (the comparison could fail): the action layer left its zero start
    assert np.abs(p0["action_net.weight"]).max() > 0


def test_actions_do_not_depend_on_torch_threads():
    from agents.loading import load_controller

    controller = load_controller(MODEL)
    obs = np.random.default_rng(0).normal(size=(64, 39)).astype(np.float32)
    before = torch.get_num_threads()
    try:
        torch.set_num_threads(1)
        a1 = controller.predict(obs)[0]
        torch.set_num_threads(2)
        a2 = controller.predict(obs)[0]
    finally:
        torch.set_num_threads(before)
    np.testing.assert_array_equal(a1, a2)


def test_the_evaluation_is_the_same_in_one_process_or_two(tmp_path):
    from agents.evaluation import MarginSettings
    from agents.protocol import Job, run_jobs

    settings = MarginSettings(n_episodes=2, n_grid=2, c_min=1.0, c_max=4.0, rel_tol=0.9, with_mos=True)
    jobs = [Job("baseline", "baseline"), Job("learned", "model", MODEL)]
    one = run_jobs(jobs, settings, {}, with_floquet=False, workers=1)
    two = run_jobs(jobs, settings, {}, with_floquet=False, workers=2)
    assert one == two
    assert one[0]["per_compliance"] != one[1]["per_compliance"]  # two different controllers: not trivially equal
    with pytest.raises(ValueError, match="workers"):
        run_jobs(jobs, settings, {}, workers=0)

"""The compliance-evaluation callback's schedule, also when a run resumes."""

from agents.callbacks import ComplianceEvalCallback
from agents.factory import load_hyperparams, make_model, make_vec_env


def test_resumed_run_evaluates_on_the_schedule_not_at_every_step(tmp_path):
    """A model that has done 1000 steps (a resumed run) next evaluates at 1024, once."""
    hp = {**load_hyperparams("ppo"), "n_steps": 64, "batch_size": 64, "n_epochs": 1}
    env = make_vec_env(2, 0, normalize=hp["normalize"], gamma=hp["gamma"])
    model = make_model("ppo", env, hp, 0)
    model.num_timesteps = 1000
    cb = ComplianceEvalCallback(tmp_path, [1.0], 1, eval_freq=256)
    model.learn(40, callback=cb, reset_num_timesteps=False)
    assert [h["timesteps"] for h in cb.history] == [1024]
    env.close()

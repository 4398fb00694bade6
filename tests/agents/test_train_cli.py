"""train.py end to end in subprocesses: smoke runs, resume (also after SIGKILL), bad input."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
TRAIN = ROOT / "train.py"
TINY = {"ppo": ["n_steps=64", "batch_size=64", "n_epochs=1"],
        "sac": ["learning_starts=64", "buffer_size=2000", "train_freq=4", "gradient_steps=1", "batch_size=64"],
        "td3": ["learning_starts=64", "buffer_size=2000", "train_freq=4", "gradient_steps=1", "batch_size=64"]}
COMMON = ["eval.freq=256", "eval.n_episodes=1", "eval.compliances=[1.0]", "checkpoint_freq=256"]


def run_train(*args, timeout=240):
    return subprocess.run([sys.executable, str(TRAIN), *args], capture_output=True, text=True, timeout=timeout,
                          cwd=ROOT)


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_smoke_run_makes_a_complete_run_directory(tmp_path, algo):
    p = run_train("--algo", algo, "--total-timesteps", "512", "--n-envs", "2", "--log-dir", str(tmp_path),
                  *TINY[algo], *COMMON)
    assert p.returncode == 0, p.stderr
    run = tmp_path / f"{algo}_1"
    for name in ("config.yml", "args.yml", "command.txt", "model.zip", "vecnormalize.pkl", "best_model.zip",
                 "best_vecnormalize.pkl", "evaluations.json", "report.json"):
        assert (run / name).is_file(), name
    assert list((run / "checkpoints").glob("model_*_steps.zip"))
    assert list((run / "tb").iterdir())
    report = json.loads((run / "report.json").read_text())
    assert report["timesteps"] >= 512
    cfg = yaml.safe_load((run / "config.yml").read_text())
    assert cfg["n_envs"] == 2 and cfg["n_timesteps"] == 512
    # a second run never overwrites the first
    p2 = run_train("--algo", algo, "--total-timesteps", "128", "--n-envs", "2", "--log-dir", str(tmp_path),
                   *TINY[algo], "eval.compliances=[]", "checkpoint_freq=128")
    assert p2.returncode == 0, p2.stderr
    assert (tmp_path / f"{algo}_2" / "model.zip").is_file()
    assert json.loads((run / "report.json").read_text()) == report


def test_resume_after_sigkill_continues_the_step_count(tmp_path):
    args = ["--algo", "ppo", "--total-timesteps", "2048", "--n-envs", "2", "--log-dir", str(tmp_path),
            *TINY["ppo"], "eval.compliances=[]", "checkpoint_freq=256"]
    proc = subprocess.Popen([sys.executable, str(TRAIN), *args], cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    ckpts = tmp_path / "ppo_1" / "checkpoints"
    deadline = time.time() + 180
    while time.time() < deadline and len(list(ckpts.glob("model_vecnormalize_*_steps.pkl"))) < 2:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    saved = sorted(int(p.name.split("_")[1]) for p in ckpts.glob("model_*_steps.zip"))
    assert saved and not (tmp_path / "ppo_1" / "model.zip").exists()  # killed before the end
    p = run_train("--resume", str(tmp_path / "ppo_1"))
    assert p.returncode == 0, p.stderr
    report = json.loads((tmp_path / "ppo_1" / "report.json").read_text())
    assert report["timesteps"] >= 2048
    # resumed from the newest checkpoint the kill left (or the one before, if it was cut short)
    (session,) = report["sessions"]
    assert session["start_timesteps"] in saved[-2:] and session["start_timesteps"] >= 256
    assert session["end_timesteps"] == report["timesteps"]
    commands = (tmp_path / "ppo_1" / "command.txt").read_text().splitlines()
    assert len(commands) == 2 and "--resume" in commands[1]


def test_bad_input_is_refused_with_the_choices(tmp_path):
    p = run_train("--algo", "dqn", "--log-dir", str(tmp_path))
    assert p.returncode != 0 and "ppo" in p.stderr and "sac" in p.stderr
    p = run_train("--algo", "ppo", "--log-dir", str(tmp_path), "n_stpes=3")
    assert p.returncode == 2 and "n_stpes" in p.stderr and "n_steps" in p.stderr
    assert not any(tmp_path.iterdir())  # nothing written before the check
    p = run_train("--resume", str(tmp_path / "nothing"))
    assert p.returncode == 2 and "not a run directory" in p.stderr


def test_refused_hyperparameters_leave_no_run_directory(tmp_path):
    p = run_train("--algo", "ppo", "--log-dir", str(tmp_path), "--total-timesteps", "64", "n_steps=abc")
    assert p.returncode == 2 and "hyperparameters were refused" in p.stderr and "Traceback" not in p.stderr
    assert not any(tmp_path.iterdir())

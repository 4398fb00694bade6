"""evaluate.py on a tiny grid, and the model loader's errors."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from agents.loading import load_controller, vecnormalize_path_for

ROOT = Path(__file__).resolve().parents[2]
TINY = ["--n-episodes", "2", "--n-grid", "2", "--c-min", "1", "--c-max", "4", "--rel-tol", "0.9", "--no-floquet"]


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A tiny PPO run (zero-residual start, a few updates)."""
    d = tmp_path_factory.mktemp("runs")
    p = subprocess.run([sys.executable, str(ROOT / "train.py"), "--algo", "ppo", "--total-timesteps", "256",
                        "--n-envs", "2", "--log-dir", str(d), "n_steps=64", "batch_size=64", "n_epochs=1",
                        "eval.compliances=[]"], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    return d / "ppo_1"


def test_evaluate_writes_the_report(tmp_path, trained):
    out = tmp_path / "ev"
    p = subprocess.run([sys.executable, str(ROOT / "evaluate.py"), "--model", str(trained / "model.zip"),
                        "--out", str(out), *TINY], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    report = json.loads((out / "report.json").read_text())
    assert set(report["controllers"]) == {"baseline", "learned"}
    base = report["controllers"]["baseline"]
    assert base["search"]["status"] == "above_range"  # the baseline crosses the stiff bridges c = 1 and 4
    assert base["critical_compliance"] is None and report["margin_ratio"] is None
    assert base["rigid"]["success_rate"] == 1.0 and base["nominal"]["success_rate"] == 1.0
    assert base["per_compliance"][0]["mos_mean"] > 0.0  # XcoM behind the leading toe at heel strike
    assert base["floquet"] is None  # --no-floquet
    for res in report["controllers"].values():
        assert {1.0, 4.0} <= {e["compliance"] for e in res["per_compliance"]}  # the grid (+ any bisection)
        assert 0.0 <= res["rigid"]["success_rate"] <= 1.0
    assert report["controllers"]["baseline"]["rigid"]["mean_abs_action"] == 0.0
    lines = (out / "report.csv").read_text().splitlines()
    assert len(lines) >= 1 + 2 * 3 and lines[0].startswith("controller,compliance")
    assert (out / "report.png").stat().st_size > 10_000
    # an existing result is never overwritten unasked
    p = subprocess.run([sys.executable, str(ROOT / "evaluate.py"), "--baseline-only", "--out", str(out), *TINY],
                       capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert p.returncode == 2 and "--overwrite" in p.stderr


def test_loader_names_the_file_and_the_problem(tmp_path, trained):
    with pytest.raises(ValueError, match="does not exist"):
        load_controller(tmp_path / "nothing.zip")
    bad = tmp_path / "corrupt.zip"
    bad.write_bytes(b"not a zip at all")
    with pytest.raises(ValueError, match=r"corrupt\.zip.*not a stable-baselines3 model"):
        load_controller(bad)
    with pytest.raises(ValueError, match=r"shape \(39,\).*gives \(44,\)"):
        load_controller(trained / "model.zip", privileged=True)
    with pytest.raises(ValueError, match="statistics file"):
        load_controller(trained / "model.zip", vecnormalize_path=bad)
    ctrl = load_controller(trained / "model.zip")
    assert ctrl.obs_rms is not None
    a, _ = ctrl.predict(np.zeros((3, 39), dtype=np.float32))
    assert a.shape == (3, 6)


def test_statistics_file_names():
    assert vecnormalize_path_for(Path("r/model.zip")) == Path("r/vecnormalize.pkl")
    assert vecnormalize_path_for(Path("r/best_model.zip")) == Path("r/best_vecnormalize.pkl")
    assert vecnormalize_path_for(Path("c/model_4096_steps.zip")) == Path("c/model_vecnormalize_4096_steps.pkl")


def test_bad_settings_are_refused(tmp_path):
    p = subprocess.run([sys.executable, str(ROOT / "evaluate.py"), "--baseline-only", "--out", str(tmp_path / "x"),
                        "--threshold", "1.5"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert p.returncode == 2 and "threshold" in p.stderr
    assert not (tmp_path / "x").exists()


def test_a_pedestrian_is_evaluated_and_a_bad_one_refused(tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location("evaluate_cli", ROOT / "evaluate.py")
    evaluate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(evaluate)
    args = evaluate.parser().parse_args(["--baseline-only", "--mass", "90", "--height", "1.70"])
    jobs, env_kwargs, _ = evaluate.make_jobs(args)
    assert env_kwargs == {"pedestrian": {"mass": 90.0, "height": 1.70}} and [j.name for j in jobs] == ["baseline"]
    args = evaluate.parser().parse_args(["--mass", "90"])  # the shipped policies on another walker
    assert Path(evaluate.output_dir(args, lambda p, overwrite=False: p)) != evaluate.PRETRAINED  # never the shipped report
    p = subprocess.run([sys.executable, str(ROOT / "evaluate.py"), "--baseline-only", "--out", str(tmp_path / "x"),
                        "--height", "2.5"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert p.returncode == 2 and "pedestrian.height (m) must lie in [1.5, 2.0]" in p.stderr
    assert not (tmp_path / "x").exists()


def test_the_resonances_of_a_pedestrian_are_at_its_own_pace():
    from agents.evaluation import resonance_compliances
    from bridgewalk_env.bridge.compliance import nominal_bridge
    from bridgewalk_env.sim.pedestrian import pedestrian_walker

    ped = {"mass": 60.0, "height": 1.60}
    c = resonance_compliances("normal", 2, ped)
    f_p = 1.0 / pedestrian_walker(ped)[2].step_time
    assert nominal_bridge().with_compliance(c[0]).first_frequency == pytest.approx(f_p, rel=1e-6)
    assert c[0] != resonance_compliances("normal", 1)[0]


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_algorithm_is_read_from_the_zip(tmp_path, algo):
    from agents.factory import load_hyperparams, make_model, make_vec_env
    from agents.loading import model_algo

    hp = load_hyperparams(algo)
    env = make_vec_env(1, 0, normalize=None)
    model = make_model(algo, env, {**hp, "buffer_size": 100} if algo != "ppo" else hp, 0)
    model.save(tmp_path / "m.zip")
    assert model_algo(tmp_path / "m.zip") == algo
    with pytest.raises(ValueError, match="no statistics file"):  # never silently unnormalised
        load_controller(tmp_path / "m.zip")
    ctrl = load_controller(tmp_path / "m.zip", vecnormalize_path="none")  # trained on raw observations
    assert ctrl.obs_rms is None
    np.testing.assert_array_equal(ctrl.predict(np.ones((2, 39), dtype=np.float32))[0], 0.0)


def test_the_env_of_the_training_run_is_found(tmp_path, trained):
    from agents.loading import training_env_kwargs

    assert training_env_kwargs(trained / "best_model.zip") == {}  # the run's config.yml
    run = tmp_path / "run"
    (run / "checkpoints").mkdir(parents=True)
    (run / "config.yml").write_text("n_envs: 2\nenv_kwargs: {privileged: true}\n")
    assert training_env_kwargs(run / "model.zip") == {"privileged": True}
    assert training_env_kwargs(run / "checkpoints" / "model_256_steps.zip") == {"privileged": True}
    assert training_env_kwargs(ROOT / "pretrained" / "ppo_s0" / "best_model.zip") == {}  # a shipped run directory
    assert training_env_kwargs(tmp_path / "elsewhere" / "m.zip") == {}

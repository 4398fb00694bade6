"""The protocol end to end: train.py --seeds, evaluate.py --runs / --policy, and their refusals."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
TINY_TRAIN = ["--algo", "ppo", "--total-timesteps", "128", "--n-envs", "2", "n_steps=64", "batch_size=64",
              "n_epochs=1", "eval.freq=128", "eval.n_episodes=1", "eval.compliances=[1.0]", "checkpoint_freq=128"]
TINY_EVAL = ["--n-episodes", "2", "--n-grid", "2", "--c-min", "1", "--c-max", "4", "--rel-tol", "0.9", "--no-floquet"]
POLICY = "def zero(obs):\n    return [0.0] * 6\n\nnot_callable = 3\n\ndef wrong(obs):\n    return [0.0] * 5\n"


def run(script, *args, timeout=600):
    return subprocess.run([sys.executable, str(ROOT / script), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    d = tmp_path_factory.mktemp("runs")
    p = run("train.py", "--seeds", "0", "1", "--log-dir", d, *TINY_TRAIN)
    assert p.returncode == 0, p.stderr
    return d


def test_one_complete_run_directory_per_seed(seeds):
    for s in (0, 1):
        run_dir = seeds / f"ppo_s{s}"
        for name in ("config.yml", "args.yml", "metadata.json", "best_model.zip", "best_vecnormalize.pkl",
                     "model.zip", "report.json"):
            assert (run_dir / name).is_file(), (run_dir, name)
        assert yaml.safe_load((run_dir / "args.yml").read_text())["seed"] == s
        meta = json.loads((run_dir / "metadata.json").read_text())
        assert meta["seed"] == s and meta["algo"] == "ppo" and "git_commit" in meta
    assert sorted(p.name for p in seeds.iterdir()) == ["ppo_s0", "ppo_s1"]


def test_existing_seed_directories_are_refused_before_training(seeds):
    before = {p: p.stat().st_mtime_ns for p in seeds.rglob("*")}
    p = run("train.py", "--seeds", "1", "2", "--log-dir", seeds, *TINY_TRAIN)
    assert p.returncode == 2 and "ppo_s1" in p.stderr and "--overwrite" in p.stderr, p.stderr
    assert {p: p.stat().st_mtime_ns for p in seeds.rglob("*")} == before  # nothing touched, no ppo_s2
    (seeds / "ppo_s3").mkdir()
    p = run("train.py", "--seeds", "3", "--overwrite", "--log-dir", seeds, *TINY_TRAIN)
    assert p.returncode == 2 and "not run directories" in p.stderr, p.stderr  # a foreign folder is never removed
    (seeds / "ppo_s3").rmdir()


@pytest.mark.parametrize("seed_args, message", [(["0", "1", "0"], "more than once"), (["-1"], "non-negative")])
def test_bad_seeds_are_refused(tmp_path, seed_args, message):
    p = run("train.py", "--seeds", *seed_args, "--log-dir", tmp_path / "runs", *TINY_TRAIN)
    assert p.returncode == 2 and message in p.stderr, p.stderr
    assert not (tmp_path / "runs").exists()


def test_evaluate_runs_and_a_policy(seeds, tmp_path):
    (tmp_path / "my_policy.py").write_text(POLICY)
    out = tmp_path / "ev"
    p = run("evaluate.py", "--runs", seeds / "ppo_s0", seeds / "ppo_s1", "--policy", f"{tmp_path / 'my_policy.py'}:zero",
            "--out", out, "--workers", "2", *TINY_EVAL)
    assert p.returncode == 0, p.stderr
    report = json.loads((out / "report.json").read_text())
    assert set(report["controllers"]) == {"baseline", "ppo", "policy"}
    ppo = report["controllers"]["ppo"]
    assert ppo["n_seeds"] == 2 and [s["seed"] for s in ppo["seeds"]] == [0, 1]
    assert [Path(r["source"]).name for r in ppo["runs"]] == ["best_model.zip"] * 2
    for entry in ppo["seeds"]:
        assert {"seed", "critical_compliance", "critical_f1", "success_curve"} <= set(entry)
        curve = [pt["compliance"] for pt in entry["success_curve"]]
        assert curve[0] == 1.0 and curve[-1] == 4.0 and curve == sorted(curve)
    assert len(ppo["critical_compliance_ci95"]) == 2 and "bootstrap" in ppo["ci_method"]
    # the zero policy is the baseline: the same episodes, the same margin
    base, pol = report["controllers"]["baseline"], report["controllers"]["policy"]
    assert pol["per_compliance"] == base["per_compliance"]
    assert "ppo/seed0" in (out / "report.csv").read_text()


@pytest.mark.parametrize("spec, message", [("no_such_module_xyz:f", "does not import"),
                                           ("{dir}/my_policy.py:nothing", "has no attribute"),
                                           ("{dir}/my_policy.py:not_callable", "not callable"),
                                           ("{dir}/my_policy.py:wrong", "shape (5,)"),
                                           ("just_a_name", "module:function")])
def test_bad_policies_are_refused_before_any_episode(tmp_path, spec, message):
    (tmp_path / "my_policy.py").write_text(POLICY)
    out = tmp_path / "ev"
    p = run("evaluate.py", "--policy", spec.format(dir=tmp_path), "--out", out, *TINY_EVAL, timeout=120)
    assert p.returncode == 2 and message in p.stderr and "--policy" in p.stderr, p.stderr
    assert not out.exists()


def test_a_folder_that_is_not_a_run_is_refused(tmp_path, seeds):
    (tmp_path / "notarun").mkdir()
    out = tmp_path / "ev"
    p = run("evaluate.py", "--runs", seeds / "ppo_s0", tmp_path / "notarun", "--out", out, *TINY_EVAL, timeout=120)
    assert p.returncode == 2 and "notarun" in p.stderr and "not a run directory" in p.stderr, p.stderr
    p = run("evaluate.py", "--runs", seeds / "ppo_s0", seeds / "ppo_s0", "--out", out, *TINY_EVAL, timeout=120)
    assert p.returncode == 2 and "given twice" in p.stderr, p.stderr
    assert not out.exists()

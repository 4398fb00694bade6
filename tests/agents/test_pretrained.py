"""The shipped policy still does what the README claims (guards it against physics changes)."""

from pathlib import Path

from agents.baseline import BaselinePolicy
from agents.evaluation import run_episodes, success_rate
from agents.loading import load_controller

ROOT = Path(__file__).resolve().parents[2]
PRETRAINED_MODEL = ROOT / "pretrained" / "ppo_s0" / "best_model.zip"  # seed 0: the default run's policy


def test_shipped_policy_crosses_a_soft_deck_where_the_baseline_falls():
    """c = 400 (f1 = 0.50 Hz), test seeds 10000-10003: the baseline falls in seed 10003 (at
    c = 398 it completes none of 20 crossings, the shipped policy all: pretrained/report.json)."""
    learned = load_controller(PRETRAINED_MODEL)
    base = run_episodes(BaselinePolicy(), [400.0], 4, seed=10_000, with_mos=False)
    ours = run_episodes(learned, [400.0], 4, seed=10_000, with_mos=False)
    assert success_rate(ours) == 1.0
    assert success_rate(base) < 1.0 and base[3].fell
    nominal = run_episodes(learned, [1.0], 2, seed=10_000, with_mos=False)
    assert success_rate(nominal) == 1.0


def test_the_shipped_seeds_meet_the_protocols_acceptance():
    """pretrained/report.json (python evaluate.py): >= 5 PPO seeds, their IQM's 95 % interval
    above the baseline's and the IQM >= 2x the baseline's margin, every seed >= 95 % on the
    rigid deck and the 10 Hz bridge; margins in compliance and in f1 (issue 18)."""
    import json

    from agents.loading import pretrained_runs

    report = json.loads((ROOT / "pretrained" / "report.json").read_text())
    base, ppo = report["controllers"]["baseline"], report["controllers"]["ppo"]
    runs = pretrained_runs(ROOT / "pretrained")
    assert ppo["n_seeds"] == len(ppo["runs"]) == len(runs) >= 5
    assert sorted(r["seed"] for r in ppo["runs"]) == [int(p.name[5:]) for p in runs]
    assert ppo["critical_compliance_ci95"][0] > base["critical_compliance_ci95"][1]
    assert ppo["critical_compliance"] >= 2.0 * base["critical_compliance"]
    assert ppo["critical_f1_ci95"][1] < base["critical_f1_ci95"][0]  # softer deck, lower f1
    for run in ppo["runs"]:
        assert run["rigid"]["success_rate"] >= 0.95 and run["nominal"]["success_rate"] >= 0.95, run["seed"]
        if run["search"]["status"] == "found":
            assert run["critical_first_frequency"] > 0.0
        else:  # passes every compliance of the range: its margin is at least the range's end
            assert run["search"]["status"] == "above_range" and run["critical_compliance_lower_bound"] == 1000.0

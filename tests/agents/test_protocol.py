"""agents.protocol: seed entries, the aggregate across seeds, censoring, the report's keys."""

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from agents.protocol import add_protocol_keys, aggregate, first_frequency, seed_entry
from bridgewalk_env.analysis.statistics import iqm

REPORT = Path(__file__).resolve().parents[2] / "pretrained" / "report.json"


@pytest.fixture(scope="module")
def report():
    return json.loads(REPORT.read_text())


def _entry(crit, status="found", seed=0):
    return {"seed": seed, "status": status, "critical_compliance": crit, "critical_f1": first_frequency(crit),
            "critical_compliance_episodes95": [crit, crit], "episodes_method": "m", "success_curve": []}


#: the keys of agents.evaluation.stability_margin's entry (and the Floquet one evaluate.py adds)
MARGIN_KEYS = ("critical_compliance", "critical_first_frequency", "critical_compliance_lower_bound", "search",
               "rigid", "nominal", "per_compliance", "floquet")


def test_protocol_keys_are_added_beside_the_old_ones(report):
    res = {k: copy.deepcopy(v) for k, v in report["controllers"]["ppo"]["runs"][0].items() if k in MARGIN_KEYS}
    before = copy.deepcopy(res)
    add_protocol_keys(res, 7, 0.9, "x.zip")
    assert {k: res[k] for k in before} == before  # nothing old changed
    assert res["seeds"][0]["seed"] == 7 and res["seeds"][0]["critical_compliance"] == res["critical_compliance"]
    assert res["critical_f1"] == pytest.approx(res["critical_first_frequency"])
    lo, hi = res["critical_compliance_ci95"]  # lo None: some replicates fail the stiffest deck ("< c_min")
    assert (lo is None or lo <= res["critical_compliance"]) and res["critical_compliance"] <= hi
    f_lo, f_hi = res["critical_f1_ci95"]
    assert f_lo == pytest.approx(first_frequency(hi))
    assert f_hi is None if lo is None else f_hi == pytest.approx(first_frequency(lo))
    # the success curve is the search's evaluations in its range, with the episode counts
    curve = res["seeds"][0]["success_curve"]
    assert [p["compliance"] for p in curve] == sorted(e["c"] for e in res["search"]["evaluations"])
    assert all(p["episodes"] == 20 for p in curve)


def test_across_seeds_the_iqm_and_a_bootstrap_interval():
    values = [100.0, 200.0, 300.0, 400.0, 5000.0]
    agg = aggregate([_entry(v, seed=k) for k, v in enumerate(values)], (1.0, 1000.0))
    assert agg["critical_compliance"] == pytest.approx(iqm(values))
    lo, hi = agg["critical_compliance_ci95"]
    assert lo < agg["critical_compliance"] < hi and "bootstrap" in agg["ci_method"]
    assert agg["n_seeds"] == 5 and [e["seed"] for e in agg["seeds"]] == list(range(5))
    assert agg["critical_f1"] == pytest.approx(first_frequency(agg["critical_compliance"]))


def test_censored_seeds_are_counted_at_the_range_ends():
    entries = [_entry(None, "above_range"), _entry(None, "below_range"), _entry(50.0), _entry(60.0)]
    agg = aggregate(entries, (1.0, 1000.0))
    assert agg["censored"] == {"below": 1, "above": 1}
    assert agg["critical_compliance"] == pytest.approx(iqm([1000.0, 1.0, 50.0, 60.0]))
    with pytest.raises(ValueError, match="at least one"):
        aggregate([], (1.0, 1000.0))


def test_f1_is_the_bridges():
    assert first_frequency(1.0) == pytest.approx(10.09, abs=0.01)
    assert first_frequency(400.0) == pytest.approx(first_frequency(1.0) / 20.0)
    assert first_frequency(None) is None


def test_a_seed_entry_of_the_baseline(report):
    e = seed_entry(report["controllers"]["baseline"], None, 0.9)
    assert e["critical_compliance"] == report["controllers"]["baseline"]["critical_compliance"]
    lo, hi = e["critical_compliance_episodes95"]
    assert hi >= e["critical_compliance"] and (lo is None or lo <= e["critical_compliance"])
    assert np.all(np.diff([p["compliance"] for p in e["success_curve"]]) > 0)


def test_a_report_shows_model_paths_relative_to_the_working_directory(tmp_path, monkeypatch):
    from agents.protocol import Job, shown_source

    monkeypatch.chdir(tmp_path)
    inside = tmp_path / "runs" / "ppo_s0" / "best_model.zip"
    assert shown_source(Job("ppo", "model", str(inside))) == str(Path("runs") / "ppo_s0" / "best_model.zip")
    assert shown_source(Job("learned", "model", "/elsewhere/m.zip")) == "/elsewhere/m.zip"
    assert shown_source(Job("policy", "policy", "pkg.mod:fn")) == "pkg.mod:fn"
    assert shown_source(Job("baseline", "baseline")) is None

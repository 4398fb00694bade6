"""The critical compliance on evaluated rates, and its episode-bootstrap interval."""

import json
from pathlib import Path

import numpy as np
import pytest

from bridgewalk_env.analysis.critical import critical_from_rates, critical_rate_interval

REPORT = Path(__file__).resolve().parents[2] / "pretrained" / "report.json"


def test_the_rule_is_the_searchs_on_its_own_evaluations():
    """On the shipped report's evaluations (grid + bisection) the rule gives the search's answer."""
    report = json.loads(REPORT.read_text())
    # one search per controller evaluated once, one per training seed of an aggregate (its runs)
    results = [(f"{name} seed {r.get('seed')}", r) for name, res in report["controllers"].items()
               for r in res.get("runs", [res])]
    assert len(results) >= 2
    for name, res in results:
        ev = res["search"]["evaluations"]
        status, crit = critical_from_rates([e["c"] for e in ev], [e["success_rate"] for e in ev],
                                           res["search"]["threshold"])
        # passing the whole range: the rule gives its top, the report a lower bound there
        expected = res["critical_compliance"] if status != "above_range" else res["critical_compliance_lower_bound"]
        assert (status, crit) == (res["search"]["status"], expected), name


def test_the_rule_on_known_curves():
    c = [1.0, 2.0, 4.0, 8.0]
    assert critical_from_rates(c, [1, 1, 0.5, 1]) == ("found", 2.0)  # the island at 8 does not count
    assert critical_from_rates(c[::-1], [1, 0.5, 1, 1]) == ("found", 2.0)  # order does not matter
    assert critical_from_rates(c, [0.85, 1, 1, 1]) == ("below_range", None)
    assert critical_from_rates(c, [1, 1, 1, 0.9]) == ("above_range", 8.0)
    with pytest.raises(ValueError, match="rates"):
        critical_from_rates(c, [1, 1, 1, 1.5])
    with pytest.raises(ValueError, match="distinct"):
        critical_from_rates([1.0, 1.0], [1, 1])


def test_a_sure_curve_has_a_point_interval():
    out = critical_rate_interval([1.0, 2.0, 4.0], [20, 20, 0], 20)
    assert (out["low"], out["high"]) == (2.0, 2.0)


def test_the_interval_follows_the_binomial_odds():
    """At 18/20 a resample passes (>= 18/20) with probability 0.68, so about a third of the
    replicates fail at c = 1: the low end is below the range; at 0/20 nothing ever passes."""
    out = critical_rate_interval([1.0, 2.0, 4.0], [18, 20, 0], 20)
    assert out["low"] is None and out["high"] == 2.0
    # at 17/20 a resample passes with probability P(Bin(20, 0.85) >= 18) = 0.40: the high end moves up
    out = critical_rate_interval([1.0, 2.0, 4.0], [20, 17, 0], 20)
    assert out["low"] == 1.0 and out["high"] == 2.0
    # one failing episode in 20 at 4.0 and none at 2.0: a resample at 4.0 fails w.p. P(Bin(20,.05)>=3)=0.075
    out = critical_rate_interval([1.0, 2.0, 4.0, 8.0], [20, 20, 19, 0], 20)
    assert out["low"] == 2.0 and out["high"] == 4.0


def test_reproducible_and_refusals():
    a = critical_rate_interval([1.0, 2.0, 4.0], [19, 18, 10], 20, seed=3)
    b = critical_rate_interval([1.0, 2.0, 4.0], [19, 18, 10], 20, seed=3)
    assert a == b
    assert critical_rate_interval([1.0, 2.0], [1, 0], 1)["low"] is None  # one episode: no interval
    with pytest.raises(ValueError, match="successes"):
        critical_rate_interval([1.0, 2.0], [21, 0], 20)
    with pytest.raises(ValueError, match="confidence"):
        critical_rate_interval([1.0, 2.0], [2, 0], 2, confidence=1.5)
    with pytest.raises(ValueError, match="threshold"):
        critical_rate_interval([1.0, 2.0], [2, 0], 2, threshold=0.0)
    assert np.isfinite(critical_rate_interval([1.0, 2.0], [2, 2], 2)["low"])

"""docs/benchmark.md is what agents.benchmark generates from the committed report files."""

import copy
import json
from pathlib import Path

from agents import benchmark

#: this checkout (the installed ``agents`` may live in site-packages, away from docs/)
ROOT = Path(__file__).resolve().parents[2]


def test_the_page_is_the_generators_output():
    reports = benchmark.load_reports(root=ROOT)
    assert reports, "no report file found under the checkout"
    text = benchmark.render(reports, root=ROOT)
    page = (ROOT / "docs" / "benchmark.md").read_text(encoding="utf-8")
    assert page == text, "docs/benchmark.md is stale: python -m agents.benchmark"


def test_the_page_follows_the_report():
    """A changed report changes the page (so the comparison above can fail), and every row is there."""
    reports = benchmark.load_reports(root=ROOT)
    text = benchmark.render(reports, root=ROOT)
    for label, _ in benchmark.ROWS:
        assert f"| {label} |" in text
    assert text.count("no results yet") == len(benchmark.REPORTS) - len(reports)  # an algorithm not yet evaluated
    changed = copy.deepcopy(reports)
    base = changed[0][1]["controllers"]["baseline"]
    base["critical_compliance"] = 12.5
    base.pop("critical_compliance_ci95", None)
    assert "**12.5**" in benchmark.render(changed, root=ROOT) and "**12.5**" not in text


def test_seeds_fill_a_row(tmp_path, monkeypatch):
    """A report with an algorithm over several seeds (evaluate.py --runs) fills its row."""
    entry = {"critical_compliance": 400.0, "critical_compliance_ci95": [300.0, 500.0], "critical_f1": 0.5,
             "critical_f1_ci95": [0.45, 0.58], "n_seeds": 5, "ci_method": "IQM",
             "seeds": [{"status": "found", "success_curve": [{"first_frequency": 10.09}]}] * 5}
    report = {"controllers": {"sac": entry}, "settings": {"c_min": 1.0, "c_max": 1000.0, "n_episodes": 20}}
    text = benchmark.render([("r.json", json.loads(json.dumps(report)))])
    row = next(line for line in text.splitlines() if line.startswith("| SAC |"))
    assert "| 5 | **400** | 300 – 500 | 0.5 | 0.45 – 0.58 | seeds |" in row

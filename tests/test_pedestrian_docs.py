"""docs/experiments.md's fig13 table for other pedestrians is tools/family/fig13_pedestrians.json."""

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _rows():
    text = (ROOT / "docs" / "experiments.md").read_text(encoding="utf-8")
    section = text.split("### fig13 for other pedestrians", 1)[1].split("\n## ", 1)[0]
    return {m.group(1): m for m in re.finditer(
        r"^\| (\w+): (\d+) kg, ([\d.]+) m \| ([\d.]+) Hz \(([\d.]+)\) \| (?:([\d.]+) \(([\d.]+) Hz\)|above ([\d.]+) \(every grid point crossed\)) \|",
        section, re.M)}


def test_the_table_holds_every_run_and_its_numbers():
    data = json.loads((ROOT / "tools" / "family" / "fig13_pedestrians.json").read_text())
    rows = _rows()
    assert set(rows) == set(data)
    for name, m in rows.items():
        d = data[name]
        assert float(m.group(2)) == d["pedestrian"]["mass"] and float(m.group(3)) == d["pedestrian"]["height"]
        assert float(m.group(4)) == pytest.approx(d["pedestrian"]["pace"], abs=0.005)
        assert float(m.group(5)) == pytest.approx(d["planned_pacing_hz"], abs=0.005)
        c = d["critical_compliance"]
        if m.group(8):  # no fall on the grid: the table says so with the grid's top
            assert c is None and d["status"] == "above_range" and all(d["grid_crossed"])
            assert float(m.group(8)) == max(d["grid"])
            continue
        assert float(m.group(6)) == pytest.approx(c, rel=0.005 if c < 100 else 0.003)
        assert float(m.group(7)) == pytest.approx(d["critical_first_frequency_hz"], abs=0.005)

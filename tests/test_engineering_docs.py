"""docs/loads.md's walker-vs-Sétra paragraph is tools/engineering/beam_30m_resonance.json."""

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _resonance():
    return json.loads((ROOT / "tools" / "engineering" / "beam_30m_resonance.json").read_text())


def test_beam_resonance_paragraph_quotes_its_result_file():
    d = _resonance()
    text = (ROOT / "docs" / "loads.md").read_text(encoding="utf-8")
    para = text.split("**The walker against Sétra's single pedestrian**", 1)[1].split("\n\n", 1)[0]
    nums = [float(x) for x in re.findall(r"(?<![\w.])(\d+\.\d+)", para)]
    w, s = d["walker"], d["setra_single_pedestrian"]
    expected = [d["first_frequency_hz"], w["pace_hz"]] + ([] if w["crossed"] else [w["x_final"]]) + [
        w["peak_acceleration"], w["rms_1s_max"], w["peak_acceleration_weighted"], s["peak_acceleration"],
        d["ratio_walker_to_setra"]]
    found = [n for n in nums if n not in (0.5, 0.4)]  # the beam's ζ % and Sétra's α1 are inputs
    assert len(found) == len(expected)
    for got, want in zip(found, expected):
        assert got == pytest.approx(want, abs=0.006)
    assert w["comfort_class"] in para
    assert ("does not cross" in para) == (not w["crossed"])


@pytest.mark.xfail(strict=True, reason="known (docs/loads.md): the knee-band walker falls on the 30 m beam at "
                   "f1 = f_p after 0.99 m/s2, 0.43 of Setra's peak (the engineering issue asks for a crossing within 2x)")
def test_the_walker_crosses_the_resonant_beam_within_a_factor_2_of_setra():
    d = _resonance()
    assert d["walker"]["crossed"] and 0.5 <= d["ratio_walker_to_setra"] <= 2.0


def test_crowd_acceptance_paragraph_quotes_its_result_file():
    d = json.loads((ROOT / "tools" / "engineering" / "crowd_30m_acceptance.json").read_text())
    text = (ROOT / "docs" / "loads.md").read_text(encoding="utf-8")
    para = text.split("**The acceptance run**", 1)[1].split("\n\n", 1)[0]
    c, o = d["crowd"], d["crowd"]["outcomes"]
    assert f"{c['n_walkers']} walkers in all, {o['crossed']} crossed, {o['walking']} still" in para
    assert f"walking, {o['fell']} fell" in para
    for value in (c["peak_acceleration"], d["moving_force"]["peak_acceleration"], d["setra"]["peak_acceleration"],
                  d["single_walker"]["peak_acceleration"]):
        assert f"{value:.2f}" in para
    assert d["single_walker"]["comfort_class"] in para
    assert c["peak_acceleration"] > d["single_walker"]["peak_acceleration"]  # the acceptance


def test_standing_paragraph_quotes_its_result_file():
    """docs/loads.md's standing-people numbers are tools/engineering/standing/standing.json's."""
    d = json.loads((ROOT / "tools" / "engineering" / "standing" / "standing.json").read_text())["result"]
    text = (ROOT / "docs" / "loads.md").read_text(encoding="utf-8")
    para = text.split("**The standing people**", 1)[1].split("\n\n", 1)[0]
    one, fifteen = d["measured"]
    beam = d["bridge"]
    assert beam["name"] == "configs/bridge/beam_30m.yaml" and beam["people"] == fifteen["people"] == 15
    expected = [(fifteen["measured"]["frequency"], 2), (100 * fifteen["measured"]["damping"], 2),
                (fifteen["simulated"]["frequency"], 3), (100 * fifteen["simulated"]["damping"], 2),
                (fifteen["added_mass"]["frequency"], 3), (100 * fifteen["added_mass"]["damping"], 2),
                (fifteen["published_sdof"]["frequency"], 3), (100 * fifteen["published_sdof"]["damping"], 2),
                (one["measured"]["frequency"], 2), (100 * one["measured"]["damping"], 2),
                (one["simulated"]["frequency"], 3), (100 * one["simulated"]["damping"], 2),
                (one["published_sdof"]["frequency"], 3), (100 * one["published_sdof"]["damping"], 2),
                (beam["simulated"]["frequency"], 3), (100 * beam["simulated"]["damping"], 2),
                (beam["added_mass"]["frequency"], 3), (beam["published_sdof"]["frequency"], 3),
                (100 * beam["published_sdof"]["damping"], 2),
                (beam["body_rigid_ground"]["frequency"], 2), (beam["body_rigid_ground"]["damping"], 2)]
    for value, digits in expected:
        assert f"{value:.{digits}f}" in para, f"{value:.{digits}f} not in the paragraph"
    for e in (one, fifteen, beam):
        assert set(e["outcomes"]) == {"standing"}

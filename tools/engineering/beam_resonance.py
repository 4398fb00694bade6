"""The interacting walker against Sétra's single pedestrian on the 30 m beam in resonance.

    python tools/engineering/beam_resonance.py [OUT.json]   (default: beside this script)

The shipped 30 m beam (``configs/bridge/beam_30m.yaml``) is tuned to the walker's pacing
frequency f_p: heel strikes per second of the shipped walker on rigid ground (its gait
family's record), as a designer tunes f1 to a pedestrian's pace. The walker crosses it (its
pace on the deck, which the deck's motion may change, is reported beside f_p; a fall is
reported with its reason and place). Sétra's single-pedestrian moving force
(``analysis.loads.simulate_crossing``, ``configs/loads/setra.yaml``: G (1 + Σ α_i sin(2π i f t
− φ_i)), α1 = 0.4, at its own speed s·f_p) crosses the same bridge at f_p; its midspan peak
is Sétra's figure. (Until 2026-12-18 f1 was the walker's pace on a first crossing at the
plan's footstep rate; the knee-band walker's pace on the deck moves with f1 — 1.743 Hz at
f1 = 1.818, 1.794 at f1 = 1.743 — so that recipe no longer lands on resonance.) Both decks are assessed with
``assess_deck`` (every retained mode). About 20 s. docs/loads.md quotes the result file
(a test holds it to it).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from bridgewalk_env.analysis.loads import simulate_crossing
from bridgewalk_env.analysis.serviceability import assess_deck
from bridgewalk_env.bridge.compliance import load_bridge
from bridgewalk_env.bridge.response import deck_node_acceleration
from bridgewalk_env.config import default_config_path
from bridgewalk_env.io import write_json
from bridgewalk_env.sim.crossing import CrossingSettings, make_simulator, run_crossing

BRIDGE = default_config_path("bridge", "beam_30m.yaml")
KEYS = ("peak_acceleration", "rms_1s_max", "peak_acceleration_weighted", "rms_1s_max_weighted", "x_peak",
        "comfort_class")


def walk(nominal, f1: float):
    bridge = nominal.with_first_frequency(f1)
    s = CrossingSettings()
    sim = make_simulator("normal", bridge, s)
    cr = run_crossing(sim, s)
    deck = assess_deck(deck_node_acceleration(sim.kdata, cr.eta_dd), bridge.deck_x, cr.dt, bridge.midspan, f1)
    return cr, deck, sim


def main(out: Path) -> dict:
    nominal = load_bridge(BRIDGE)
    f_w = pacing_frequency()
    cr, deck, sim = walk(nominal, f_w)
    bridge = nominal.with_first_frequency(f_w)
    code = simulate_crossing(bridge, f_w)
    summary = code.summary()
    setra = {"peak_acceleration": code.peak_midspan, "pacing_frequency": f_w, "speed": summary["speed"],
             "weight": summary["weight"], "comfort_class": summary["midspan"]["comfort_class"]}
    result = {
        "bridge": str(Path(BRIDGE).name),
        "first_frequency_hz": f_w,
        "walker": {"crossed": cr.crossed, "pace_hz": cr.summary["cadence"] / 60.0, "speed": cr.summary["speed"],
                   "fall_reason": cr.summary.get("fall_reason"), "x_final": cr.summary.get("x_final"),
                   "time": cr.summary.get("time"), **{k: deck[k] for k in KEYS}},
        "setra_single_pedestrian": setra,
        "ratio_walker_to_setra": deck["peak_acceleration"] / setra["peak_acceleration"],
    }
    write_json(out, result)
    return result


def pacing_frequency() -> float:
    """The shipped walker's heel strikes per second on rigid ground, Hz (its family record)."""
    from bridgewalk_env.gait.family import GaitFamily

    family = GaitFamily.load("normal")
    return family.reference_pace(family.reference_height)


if __name__ == "__main__":
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("beam_30m_resonance.json")
    print(json.dumps(main(path), indent=2))

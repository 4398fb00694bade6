"""fig13's critical compliance for a few pedestrians, summarised from ``bridgewalk experiment`` runs.

Run (each about a minute):
    bridgewalk experiment fig13 --gait normal --mass 55 --height 1.60 --out DIR/light
    bridgewalk experiment fig13 --gait normal --mass 110 --height 1.90 --out DIR/heavy
    bridgewalk experiment fig13 --gait normal --pace 1.6 --out DIR/slow
    bridgewalk experiment fig13 --gait normal --pace 2.2 --out DIR/fast
    bridgewalk experiment fig13 --gait normal --mass 75 --height 1.80 --out DIR/reference
then ``PYTHONPATH=$PWD python tools/family/fig13_pedestrians.py DIR OUT.json``: per run the
pedestrian (its pace filled in), its planned pacing frequency, the critical compliance and
its bracket, the first frequency there, and the grid points crossed and fallen.
"""
import json
import sys
from pathlib import Path

from bridgewalk_env.bridge.compliance import make_bridge
from bridgewalk_env.io import write_json
from bridgewalk_env.sim.pedestrian import pedestrian_walker


def main():
    root, out = Path(sys.argv[1]), sys.argv[2]
    rows = {}
    for d in sorted(p for p in root.iterdir() if (p / "fig13" / "fig13.json").exists()):
        data = json.loads((d / "fig13" / "fig13.json").read_text())
        ped_given = data["metadata"]["config"]["pedestrian"] or {}
        ped, body, plan, _ = pedestrian_walker(ped_given, "normal")
        r = data["result"]["normal"]
        c = r["critical_compliance"]
        rows[d.name] = {
            "pedestrian": ped.to_dict(), "weight_n": body.weight, "planned_pacing_hz": 1.0 / plan.step_time,
            "status": r["status"], "critical_compliance": c, "bracket": r["bracket"],
            "critical_first_frequency_hz": None if c is None else make_bridge(c).first_frequency,
            "non_monotonic": r["non_monotonic"],
            "grid": r["grid"], "grid_crossed": r["grid_crossed"], "git_commit": data["metadata"]["git_commit"]}
        print(d.name, ped.to_dict(), r["status"], c, r["bracket"])
    write_json(out, rows)


if __name__ == "__main__":
    main()

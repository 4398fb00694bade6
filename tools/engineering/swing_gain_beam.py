"""The shipped walker on the 30 m beam at F1 with the swing leg's speed feedback changed
(docs/gait.md, "A lead: the swing leg's speed feedback"; docs/loads.md).

PYTHONPATH=$PWD python tools/engineering/swing_gain_beam.py F1 GAIN [GAIN ...]
(every other gain shipped): per gain crossed or the fall reason, where, and the pace on the deck.
"""
import sys
from dataclasses import replace
from bridgewalk_env.bridge.compliance import load_bridge
from bridgewalk_env.config import default_config_path
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.sim.crossing import CrossingSettings, run_crossing
from bridgewalk_env.sim.simulator import WalkSimulator
nominal = load_bridge(default_config_path("bridge", "beam_30m.yaml"))
f1 = float(sys.argv[1])
for sw in map(float, sys.argv[2:]):
    g = load_baseline_gains("normal"); g = replace(g, balance=replace(g.balance, swing_velocity_gain=sw))
    s = CrossingSettings(); bridge = nominal.with_first_frequency(f1)
    sim = WalkSimulator("normal", bridge=bridge, dt=s.dt, ctrl_dt=s.ctrl_dt, approach=s.approach, gains=g)
    cr = run_crossing(sim, s); su = cr.summary
    print("f1 %.3f swing %.3f crossed %s %s x %.1f pace %.3f" % (f1, sw, cr.crossed, su.get("fall_reason"), su.get("x_final", 0), su["cadence"] / 60), flush=True)

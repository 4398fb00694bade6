"""accept_plan.py's measures for the shipped normal gait and gains (env CTRL_DT, default 0.01 s).
PYTHONPATH=$PWD python tools/walker_load/accept.py"""
import os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from accept_plan import report
from bridgewalk_env.sim.simulator import WalkSimulator
report(WalkSimulator("normal", ctrl_dt=float(os.environ.get("CTRL_DT", "0.01"))))

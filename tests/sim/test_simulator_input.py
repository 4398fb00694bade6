"""Bad input to the walking simulator and the gait plan is refused up front."""

import numpy as np
import pytest

from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.gait.library import gait_path, load_gait
from bridgewalk_env.gait.spline import GaitPlan
from bridgewalk_env.sim.simulator import WalkSimulator


def test_bad_simulator_arguments():
    with pytest.raises(ValueError, match="ctrl_dt must be a positive multiple"):
        WalkSimulator("normal", ctrl_dt=0.0015)
    with pytest.raises(ValueError, match="approach must be >= 0"):
        WalkSimulator("normal", approach=-1.0)
    with pytest.raises(ValueError, match="gait must be one of normal, legs-together"):
        WalkSimulator("skipping")
    with pytest.raises(FileNotFoundError, match="missing"):
        WalkSimulator("/nonexistent/skipping.json")
    with pytest.raises(ValueError, match="no baseline gains for gait 'skipping'"):
        load_baseline_gains("skipping")


def test_a_tuned_gains_record_is_read_and_a_plan_file_is_not_one(tmp_path):
    """``load_tuned_gains`` reads a tuner's record (its ``gains_full``) and refuses another file."""
    import json
    from dataclasses import asdict

    from bridgewalk_env.control.baseline import load_tuned_gains

    gains = load_baseline_gains("normal")
    rec = tmp_path / "tune.json"
    rec.write_text(json.dumps({"gains_full": asdict(gains)}))
    assert load_tuned_gains(rec) == gains
    with pytest.raises(ValueError, match="not a gains tuner's record"):
        load_tuned_gains(gait_path("normal"))


def test_plan_torso_must_be_a_yes_or_no(tmp_path):
    """A quoted "no" in baseline.yaml is a truthy string: refused, naming the key."""
    import yaml

    from bridgewalk_env.config import default_config_path

    raw = yaml.safe_load(default_config_path("control", "baseline.yaml").read_text())
    raw["legs_together"]["balance"]["plan_torso"] = "no"
    bad = tmp_path / "baseline.yaml"
    bad.write_text(yaml.safe_dump(raw))
    with pytest.raises(ValueError, match="plan_torso must be true or false"):
        load_baseline_gains("legs-together", bad)
    assert load_baseline_gains("legs-together").balance.plan_torso is True
    assert load_baseline_gains("normal").balance.plan_torso is False


def test_a_failed_step_leaves_the_state_untouched():
    """A diverging step commits nothing: state, clock, bridge and controller state stay."""
    sim = WalkSimulator("normal")
    sim.reset()
    sim.step()
    before = (sim.q.copy(), sim.clock.copy(), sim.ctrl_state.copy(), sim.t)
    sim.uff[:] = 1e12  # absurd feed-forward: the step diverges
    sim.gain_array[2] = 1e12  # (no torque limit to stop it)
    assert not sim.step()
    assert sim.fall_reason
    np.testing.assert_array_equal(sim.q, before[0])
    np.testing.assert_array_equal(sim.clock, before[1])
    np.testing.assert_array_equal(sim.ctrl_state, before[2])
    assert sim.t == before[3]


def test_plan_validation():
    plan = load_gait("normal")
    kw = dict(name="x", step_time=0.5, phases=plan.phases, points=plan.points, torso=plan.torso)
    with pytest.raises(ValueError, match="step_length"):
        GaitPlan(**kw, step_length=-1.0)
    with pytest.raises(ValueError, match="touchdowns"):
        GaitPlan(**kw, touchdowns=(7.0,))
    with pytest.raises(ValueError, match="torso"):
        GaitPlan(**dict(kw, torso=np.r_[plan.torso[:4], np.nan]))

"""Crossing mechanics, deck-acceleration consistency, bad input, config and CLI refusals.

These tests check the experiment machinery and physics consistency, not how far the
current baseline walks (its gains are being re-tuned).
"""

import argparse

import numpy as np
import pytest

from bridgewalk_env.bridge import Bridge
from bridgewalk_env.config import default_config_path, load_yaml
from bridgewalk_env.bridge.compliance import check_compliance, make_bridge
from bridgewalk_env.bridge.plotting import nice_scale
from bridgewalk_env.bridge.response import deck_rows
from bridgewalk_env.experiments.common import load_experiment_config
from bridgewalk_env.sim.crossing import (CrossingSettings, deck_acceleration, make_simulator, modal_acceleration,
                                         run_crossing)


@pytest.fixture(scope="module")
def sim():
    return make_simulator("normal", make_bridge(1.0), CrossingSettings(ctrl_dt=1e-3))


def test_config_loads_and_is_strict():
    cfg = load_experiment_config()
    assert cfg.fig13.c_min < cfg.fig13.c_max
    with pytest.raises(ValueError, match="experiments.bogus"):
        load_experiment_config({"bogus": 1})
    with pytest.raises(ValueError, match="c_min"):
        load_experiment_config({"fig13": {"c_min": 10.0, "c_max": 5.0}})


@pytest.mark.parametrize("c", [0.0, -1.0, 1e-3, 5000.0, float("nan")])
def test_compliance_outside_allowed_range(c):
    with pytest.raises(ValueError, match="compliance"):
        make_bridge(c)
    with pytest.raises(ValueError):
        check_compliance(c)


def test_walker_placed_off_the_bridge(sim):
    for x0 in (sim.deck_end + 1.0, 5.0, -50.0):
        with pytest.raises(ValueError, match="placed"):
            run_crossing(sim, x0=x0, record=False)


def test_rigid_ground_needs_a_goal():
    rigid = make_simulator("normal", None)
    with pytest.raises(ValueError, match="end_x"):
        run_crossing(rigid, record=False)


def test_bridge_shorter_than_one_step():
    d = load_yaml(default_config_path("bridge", "default.yaml"))
    d["geometry"].update(n_panels=2, panel_length=0.25, depth=0.25, panel_segments=1)
    d["modal"]["cutoff_frequency"] = 5000.0
    short = Bridge.from_config(d)
    assert short.span < 0.55
    s = make_simulator("normal", short)
    with pytest.raises(ValueError, match="shorter than one step"):
        run_crossing(s, record=False)


def test_divergence_is_reported():
    # run_crossing resets the walker, so poison the state right after its reset
    s = make_simulator("normal", make_bridge(1.0))
    orig = s.reset

    def poisoned_reset(*a, **k):
        orig(*a, **k)
        s.qd[:] = np.nan

    s.reset = poisoned_reset
    cr = run_crossing(s)
    assert not cr.crossed and cr.summary["fell"]
    assert cr.summary["stop_reason"] == "fell"
    assert cr.summary["fall_reason"] in ("non-finite state", "singular mass matrix", "contact solver failed")
    assert cr.t.size == 0  # nothing finite to record


def test_deck_acceleration_matches_the_modal_velocity_change(sim):
    """η̈ from the modal equation vs Δη̇/Δt of the exact step, walking on the deck (ctrl_dt = dt)."""
    sim.reset(x0=sim.bridge.deck_x0)
    acc, fd = [], []
    prev = sim.etad.copy()
    for _ in range(600):
        if not sim.step():
            break
        acc.append(modal_acceleration(sim))
        fd.append((sim.etad - prev) / sim.ctrl_dt)
        prev = sim.etad.copy()
    acc, fd = np.array(acc), np.array(fd)
    assert acc.shape[0] > 300
    rms = np.sqrt(np.mean(fd[:, 0] ** 2))
    assert rms > 0
    assert np.sqrt(np.mean((acc[:, 0] - fd[:, 0]) ** 2)) < 0.1 * rms  # mode 1 (10 Hz)
    # the kernel map at x equals the Python row of the modes
    x = 0.5 * sim.bridge.span
    a = deck_acceleration(sim, [x])[0]
    assert a == pytest.approx(deck_rows(sim.bridge, x)[0] @ modal_acceleration(sim), rel=1e-9, abs=1e-12)
    # band-limited: only mode 1 below 15 Hz on the nominal bridge
    ab = deck_acceleration(sim, [x], max_frequency=15.0)[0]
    assert ab == pytest.approx(deck_rows(sim.bridge, x)[0][0] * modal_acceleration(sim)[0], rel=1e-9, abs=1e-12)


def test_short_crossing_record_is_consistent():
    """A crossing stopped early by a tight time limit: records line up, the deck sags under the walker."""
    s = make_simulator("normal", make_bridge(4.0))
    cr = run_crossing(s, CrossingSettings(time_factor=0.2))  # limit ≈ 0.2 × planned time
    assert cr.summary["stop_reason"] in ("time limit", "fell")
    n = cr.t.size
    assert n > 100
    for arr in (cr.q, cr.grf, cr.deck_y, cr.eta, cr.a_mid, cr.a_under, cr.uy_mid, cr.x_cop):
        assert arr.shape[0] == n
    np.testing.assert_allclose(np.diff(cr.t), s.ctrl_dt, rtol=1e-9)
    on = cr.q[:, 0] > cr.deck_x0 + 0.5
    assert on.any()
    assert cr.deck_y[on].mean() < 0.0  # down under the walker
    assert cr.uy_mid[on].mean() < 0.0
    assert abs(cr.grf[on, :, 1].sum(axis=1).mean() / cr.weight - 1.0) < 0.25


def test_nice_scale():
    assert nice_scale(4.8e-4, 0.1) == 200.0
    assert nice_scale(0.03, 0.1) == 2.0
    assert nice_scale(0.0) == 1.0


def test_cli_refuses_to_overwrite(tmp_path):
    from bridgewalk_env.cli import experiment

    (tmp_path / "fig12").mkdir()
    (tmp_path / "fig12" / "fig12.json").write_text("{}")
    p = argparse.ArgumentParser()
    experiment.add_arguments(p)
    args = p.parse_args(["fig12", "--out", str(tmp_path)])
    with pytest.raises(ValueError, match="overwrite"):
        experiment.run(args)
    assert (tmp_path / "fig12" / "fig12.json").read_text() == "{}"
    args = p.parse_args(["all", "--out", str(tmp_path)])
    with pytest.raises(ValueError, match="overwrite"):  # checked before anything runs
        experiment.run(args)
    assert sorted(x.name for x in tmp_path.iterdir()) == ["fig12"]


@pytest.mark.slow
def test_normal_gait_crosses_the_default_bridge():
    s = make_simulator("normal", make_bridge(1.0))
    assert run_crossing(s, record=False).crossed


def test_an_experiment_walks_a_pedestrian_and_records_it(tmp_path, capsys):
    import json

    from bridgewalk_env.cli import main

    assert main(["experiment", "fig11", "--mass", "100", "--height", "1.70", "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "fig11" / "fig11.json").read_text())
    assert data["metadata"]["config"]["pedestrian"] == {"mass": 100.0, "height": 1.70}
    assert data["result"]["crossed"]


@pytest.mark.parametrize("argv, message", [(("fig11", "--mass", "20"), r"pedestrian.mass \(kg\) must lie in"),
                                           (("fig10", "--pace", "1.9"), "outside the legs-together gait family")])
def test_an_experiment_refuses_a_bad_pedestrian_before_it_runs(tmp_path, capsys, argv, message):
    import re

    from bridgewalk_env.cli import main

    code = main(["experiment", *argv, "--out", str(tmp_path / "x")])
    assert code == 2 and re.search(message, capsys.readouterr().err)
    assert not (tmp_path / "x").exists()

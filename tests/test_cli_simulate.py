"""The `bridgewalk simulate` and `bridgewalk gait` commands (in process)."""

import json
import re

import numpy as np
import pytest

from bridgewalk_env.gait.family import GaitFamily

from bridgewalk_env.cli import main
from bridgewalk_env.config import default_config_path


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_simulate_walks_and_writes_the_trajectory(capsys, tmp_path):
    code, out, _ = run(capsys, "simulate", "--gait", "normal", "--steps", "3", "--json",
                       "--save", str(tmp_path / "t.npz"), "--plot", str(tmp_path / "plots"))
    assert code == 0
    summary = json.loads(out)
    assert {"steps_completed", "fell", "fall_reason", "step_length_mean", "cadence", "speed"} <= set(summary)
    traj = np.load(tmp_path / "t.npz")
    n = len(traj["t"])
    assert traj["q"].shape == (n, 9) and traj["qd"].shape == (n, 9) and traj["u"].shape == (n, 6)
    assert traj["grf"].shape == (n, 2, 2) and traj["deck_y"].shape == (n, 2)
    assert (tmp_path / "plots" / "stick_figures.png").stat().st_size > 1000


def test_simulate_on_a_soft_bridge_reports_it(capsys):
    code, out, _ = run(capsys, "simulate", "--ground", "bridge", "--compliance", "4", "--steps", "2", "--json")
    assert code == 0
    summary = json.loads(out)
    assert summary["compliance"] == 4.0
    assert summary["first_frequency_hz"] == pytest.approx(10.094 / 2, rel=1e-3)


def test_simulate_refuses_bad_input_and_overwrites(capsys, tmp_path):
    code, _, err = run(capsys, "simulate", "--compliance", "4", "--steps", "2")
    assert code == 2 and "--ground bridge" in err
    code, _, err = run(capsys, "simulate", "--steps", "0")
    assert code == 2 and "--steps" in err
    target = tmp_path / "t.npz"
    target.write_bytes(b"keep")
    code, _, err = run(capsys, "simulate", "--steps", "1", "--save", str(target))
    assert code == 2 and "--overwrite" in err
    assert target.read_bytes() == b"keep"
    code, _, err = run(capsys, "simulate", "--ground", "bridge", "--compliance", "-1", "--steps", "1")
    assert code == 2 and "compliance" in err


def test_simulate_walks_a_pedestrian_and_reports_it(capsys):
    code, out, _ = run(capsys, "simulate", "--mass", "90", "--height", "1.70", "--steps", "8", "--json")
    assert code == 0
    summary = json.loads(out)
    ped = summary["pedestrian"]
    assert ped["mass"] == 90.0 and ped["height"] == 1.7
    assert summary["cadence"] / 60 == pytest.approx(ped["pace"], rel=0.03)
    code, out, _ = run(capsys, "simulate", "--steps", "2", "--json")
    ref = next(a.walked_pace for a in GaitFamily.load("normal").anchors if a.plan == "normal")
    assert json.loads(out)["pedestrian"] == {"mass": 75.0, "height": 1.8, "pace": pytest.approx(ref, abs=1e-9)}


@pytest.mark.parametrize("argv, message", [
    (("--mass", "200"), r"pedestrian.mass \(kg\) must lie in \[45.0, 120.0\]"),
    (("--height", "nan"), "pedestrian.height"),
    (("--pace", "2.38", "--height", "2.0"), "outside the normal gait family: at this height it walks"),
    (("--gait", "stand", "--pace", "2.0"), "--pace needs a walking gait")])
def test_simulate_refuses_a_bad_pedestrian(capsys, argv, message):
    code, _, err = run(capsys, "simulate", "--steps", "2", *argv)
    assert code == 2
    assert re.search(message, err), err


def test_stand_demo(capsys):
    code, out, _ = run(capsys, "simulate", "--gait", "stand", "--duration", "1", "--json")
    assert code == 0
    summary = json.loads(out)
    assert not summary["fell"] and summary["steps_completed"] == 0


def test_gait_optimize_refuses_to_overwrite(capsys, tmp_path):
    target = tmp_path / "g.json"
    target.write_text("{}")
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", "--maxiter", "1", "--out", str(target))
    assert code == 2 and "--overwrite" in err


def test_gait_tune_writes_gains_that_load(capsys, tmp_path):
    """A tiny tuning run: the record holds every gain, a score in [0, 1] and its settings."""
    from bridgewalk_env.sim.tune import GAIN_BOUNDS, GAIN_NAMES

    target = tmp_path / "gains.json"
    code, out, err = run(capsys, "gait", "tune", "--gait", "normal", "--maxiter", "1", "--popsize", "2",
                         "--steps", "2", "--starts", "0", "--out", str(target))
    assert code == 0, err
    record = json.loads(target.read_text())
    assert set(record["gains"]) == set(GAIN_NAMES)
    for name, (lo, hi) in zip(GAIN_NAMES, GAIN_BOUNDS):
        assert lo <= record["gains"][name] <= hi
    assert 0.0 <= record["robustness"] <= 1.0 and record["settings"]["steps"] == 2
    # the written gains are the ones scored: a fresh simulator with them scores the same
    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.sim.tune import gains_from_vector, robustness, vector_from_gains
    from bridgewalk_env.sim.simulator import WalkSimulator

    shipped = load_baseline_gains("normal")
    assert gains_from_vector(vector_from_gains(shipped), shipped) == shipped
    tuned = gains_from_vector([record["gains"][n] for n in GAIN_NAMES], shipped)
    assert robustness(WalkSimulator("normal", gains=tuned), (None,), 2) == record["robustness"]
    code, _, err = run(capsys, "gait", "tune", "--gait", "normal", "--out", str(target))
    assert code == 2 and "--overwrite" in err
    code, _, err = run(capsys, "gait", "tune", "--gait", "normal", "--steps", "0", "--out", str(tmp_path / "x.json"))
    assert code == 2 and "--steps" in err and not (tmp_path / "x.json").exists()
    code, _, err = run(capsys, "gait", "tune", "--gait", "normal", "--workers", "0", "--out", str(tmp_path / "x.json"))
    assert code == 2 and "--workers" in err and not (tmp_path / "x.json").exists()


def test_gait_optimize_continues_from_the_shipped_gait(capsys, tmp_path):
    """--continue centres the box on the shipped plan: its J cannot get worse (DE keeps x0)."""
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.gait.inverse_dynamics import footstep_cost
    from bridgewalk_env.human.body import HumanBody

    target = tmp_path / "g.json"
    code, out, err = run(capsys, "gait", "optimize", "--gait", "normal", "--continue", "--maxiter", "1",
                         "--popsize", "2", "--workers", "1", "--out", str(target))
    assert code == 0, err
    body = HumanBody.default()
    shipped = footstep_cost(load_gait("normal"), body)
    result = load_gait(target)
    assert footstep_cost(result, body) <= shipped + 1e-12
    record = result.meta["optimisation"]
    assert record["previous_rounds"] and record["J_start"] == pytest.approx(shipped)
    # the search box is centred on the shipped plan (default half-width 6 deg)
    moved = np.abs(result.points - load_gait("normal").points)
    assert np.degrees(moved).max() <= 6.0 + 1e-9


def test_gait_optimize_starts_from_a_previous_round(capsys, tmp_path):
    """--start FILE centres the box on that file's plan and keeps its record as a previous
    round; a file of another gait is refused before any work."""
    from bridgewalk_env.gait.library import load_gait

    first, second = tmp_path / "r1.json", tmp_path / "r2.json"
    args = ("--maxiter", "1", "--popsize", "2", "--workers", "1", "--joint-range", "0.5")
    assert run(capsys, "gait", "optimize", "--gait", "normal", "--continue", *args, "--out", str(first))[0] == 0
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", "--start", str(first), *args,
                       "--out", str(second))
    assert code == 0, err
    r1, r2 = load_gait(first), load_gait(second)
    assert np.degrees(np.abs(r2.points - r1.points)).max() <= 0.5 + 1e-9
    assert len(r2.meta["optimisation"]["previous_rounds"]) == len(r1.meta["optimisation"]["previous_rounds"]) + 1
    code, _, err = run(capsys, "gait", "optimize", "--gait", "legs-together", "--start", str(first), *args,
                       "--out", str(tmp_path / "r3.json"))
    assert code == 2 and "'normal' gait" in err and not (tmp_path / "r3.json").exists()


def test_gait_optimize_takes_cost_weights(capsys, tmp_path):
    """--weight KEY=VALUE reaches the footstep cost and its record; a bad key lists the keys."""
    target = tmp_path / "g.json"
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", "--weight", "hops=1", "--out", str(target))
    assert code == 2 and "footsteps" in err and "impact" in err and not target.exists()
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", "--weight", "impact=-1", "--out", str(target))
    assert code == 2 and ">= 0" in err and not target.exists()
    code, out, err = run(capsys, "gait", "optimize", "--gait", "normal", "--maxiter", "1", "--popsize", "2",
                         "--workers", "1", "--weight", "footsteps=3", "--weight", "impact=7", "--out", str(target))
    assert code == 0, err
    weights = json.loads(target.read_text())["optimisation"]["weights"]
    assert weights["footsteps"] == 3 and weights["impact"] == 7.0 and weights["slip"] == 20.0


def test_graded_robustness_ranks_a_stamping_walker_above_a_fall():
    """The clipped score gives 0 to a walker that stamps at 2.2 body weights and to one that
    falls at once; the graded one ranks them, and both give 1 to an ideal walk."""
    from types import SimpleNamespace

    from bridgewalk_env.sim.tune import robustness

    plan = SimpleNamespace(step_length=0.55, step_time=0.55)
    body = SimpleNamespace(weight=700.0)

    class Fake:
        def __init__(self, steps, peak):
            self.plan, self.body, self.ctrl_dt, self.steps, self.peak = plan, body, 0.01, steps, peak

        def reset(self, seed=None, perturb=False):
            pass

        def run(self, n, record=False):
            grf = np.zeros((200, 2, 2))
            grf[:, 0, 1] = 0.5 * body.weight
            grf[120, 0, 1] = self.peak * body.weight
            return {"steps_completed": self.steps, "step_length_mean": 0.55 if self.steps else None,
                    "speed": 1.0 if self.steps else 0.0, "trajectory": {"grf": grf}}

    ideal, stamps, falls = Fake(10, 1.2), Fake(10, 2.2), Fake(0, 1.2)
    assert robustness(ideal, (None,), 10) == robustness(ideal, (None,), 10, graded=True) == 1.0
    assert robustness(stamps, (None,), 10) == 0.0 == robustness(falls, (None,), 10)
    graded = robustness(stamps, (None,), 10, graded=True)
    assert graded == pytest.approx(np.exp(-3 * 0.7 / 0.5)) and graded > robustness(falls, (None,), 10, graded=True)


def test_the_load_factor_scores_a_person_above_a_hopping_walker():
    """robustness(load=True) multiplies the nominal walk by the load factor: 1 for a walk
    inside every band of a person, 1 − Σ deficits (or exp(−3 Σ)) for one that hops."""
    from types import SimpleNamespace

    from bridgewalk_env.gait.load import gait_load, person_deficits
    from bridgewalk_env.gait.normative import load_normative
    from bridgewalk_env.sim.tune import load_factor, robustness

    weight, dt, stride = 700.0, 0.01, 1.1

    def walk(stance):  # each foot carries people's mean profile (Gutenberg), joints follow Fukuchi's means
        nm = load_normative()
        raw = lambda u: np.interp(100.0 * u, nm.stance_percent, nm.force_mean)  # noqa: E731
        scale = 1.0 / (2 * stance * raw(np.linspace(0, 1, 100001)).mean())
        t = np.arange(0.0, 16 * stride, dt)
        grf = np.zeros((t.size, 2, 2))
        for f in (0, 1):
            ph = ((t - 0.5 * f * stride) % stride) / stride
            grf[:, f, 1] = np.where(ph < stance, scale * raw(np.minimum(ph / stance, 1.0)) * weight, 0.0)
        q = np.zeros((t.size, 9))
        q[:, 1] = 1.0 - 0.02 * np.cos(4 * np.pi * t / stride - np.pi * stance / 0.5 * 2)
        pct = 100.0 * (t % stride) / stride
        for f in (0, 1):
            p = (pct - 50.0 * f) % 100.0
            for j in range(3):
                q[:, 3 + 3 * f + j] = np.radians(np.interp(p, nm.cycle_percent, nm.angle_mean[:, j]))
        return {"t": t, "q": q, "grf": grf}

    class Fake:
        plan = SimpleNamespace(step_length=0.55, step_time=0.55)
        body = SimpleNamespace(weight=weight)
        ctrl_dt, strikes_per_footstep = dt, 1

        def __init__(self, traj):
            self.traj = traj

        def reset(self, seed=None, perturb=False):
            pass

        def run(self, n, record=False):
            return {"steps_completed": n, "step_length_mean": 0.55, "speed": 1.0, "trajectory": self.traj}

    person, hopper = Fake(walk(0.61)), Fake(walk(0.50))
    assert load_factor(person, person.traj) == 1.0
    d = sum(person_deficits(gait_load(hopper.traj["t"], hopper.traj["q"], hopper.traj["grf"], weight,
                                      normative=load_normative())).values())
    assert d > 1.0 and load_factor(hopper, hopper.traj) == 0.0
    assert load_factor(hopper, hopper.traj, graded=True) == pytest.approx(np.exp(-3 * d))
    assert robustness(person, (None,), 10, load=True) == robustness(person, (None,), 10) == 1.0
    r0 = robustness(hopper, (None,), 10, graded=True)  # its other factors (support: it hops)
    assert robustness(hopper, (None, 0), 10, graded=True, load=True) == pytest.approx(
        r0 * 0.5 * (1.0 + np.exp(-3 * d)))  # the factor judges the nominal start only


def test_simulate_reports_the_walking_load_and_draws_it_beside_people(capsys, tmp_path):
    """12 footsteps: the JSON has the gait_load block (the measures of gait.load on
    the same walk, after 4 footsteps), the plot the figure against the normative bands."""
    from bridgewalk_env.gait.load import gait_load
    from bridgewalk_env.gait.normative import load_normative
    from bridgewalk_env.sim.simulator import WalkSimulator

    code, out, _ = run(capsys, "simulate", "--gait", "normal", "--steps", "12", "--json",
                       "--plot", str(tmp_path / "plots"))
    assert code == 0
    g = json.loads(out)["gait_load"]
    sim = WalkSimulator("normal")
    tr = sim.run(12, record=True)["trajectory"]
    ref = gait_load(tr["t"], tr["q"], tr["grf"], sim.body.weight, normative=load_normative())
    assert g["stance_fraction"] == ref.stance_fraction and g["total_force"] == ref.total_force
    assert set(g["joint_coverage"]) == {"hip", "knee", "ankle"}
    assert (tmp_path / "plots" / "gait_vs_people.png").stat().st_size > 10_000
    code, out, _ = run(capsys, "simulate", "--gait", "normal", "--steps", "3", "--json")
    assert json.loads(out)["gait_load"] is None  # too short to measure after 4 footsteps


def test_gait_optimize_takes_the_recombination(capsys, tmp_path):
    """--recombination reaches DE and the record; outside (0, 1] it is refused, naming it,
    before any work (no file)."""
    from bridgewalk_env.gait.library import load_gait

    target = tmp_path / "g.json"
    args = ("--maxiter", "1", "--popsize", "2", "--workers", "1", "--joint-range", "0.5")
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", "--continue", *args, "--recombination", "0.2",
                       "--out", str(target))
    assert code == 0, err
    assert load_gait(target).meta["optimisation"]["settings"]["recombination"] == 0.2
    bad = tmp_path / "bad.json"
    code, _, err = run(capsys, "gait", "optimize", "--gait", "normal", *args, "--recombination", "1.5", "--out", str(bad))
    assert code == 2 and "recombination must lie in (0, 1]" in err and not bad.exists()


def test_gait_optimize_polishes_alone(capsys, tmp_path):
    """--maxiter 0 --polish N: Powell on the start only, recorded in the gait file; J does
    not rise. --maxiter 0 without --polish is refused before any work (no file)."""
    from bridgewalk_env.gait.library import load_gait

    target = tmp_path / "p.json"
    args = ("--gait", "normal", "--continue", "--workers", "1", "--joint-range", "0.5", "--maxiter", "0")
    code, out, err = run(capsys, "gait", "optimize", *args, "--polish", "12", "--out", str(target))
    assert code == 0, err
    record = load_gait(target).meta["optimisation"]
    assert record["settings"]["polish"] == 12 and record["polish"]["evaluations"] <= 12
    assert json.loads(out)["J_optimised"] <= json.loads(out)["J_start"] + 1e-12
    bad = tmp_path / "bad.json"
    code, _, err = run(capsys, "gait", "optimize", *args, "--out", str(bad))
    assert code == 2 and "needs polish" in err and not bad.exists()


def test_simulate_crosses_your_own_beam_and_reports_the_deck(capsys, tmp_path):
    """The contract: `simulate --bridge FILE --json` has a `deck` section; the .npz the deck
    acceleration history; the midspan figures agree with a direct evaluation of the record."""
    from bridgewalk_env.analysis.serviceability import max_running_rms
    from bridgewalk_env.config import default_config_path

    beam = str(default_config_path("bridge", "beam_30m.yaml"))
    npz = tmp_path / "beam.npz"
    code, out, _ = run(capsys, "simulate", "--bridge", beam, "--steps", "12", "--json", "--save", str(npz))
    assert code == 0
    summary = json.loads(out)
    assert summary["ground"] == "bridge" and summary["bridge"]["kind"] == "beam"
    assert summary["stop_reason"] == "steps" and summary["steps_completed"] == 12
    deck = summary["deck"]
    assert {"peak_acceleration", "rms_1s_max", "peak_acceleration_weighted", "comfort_class"} <= set(deck)
    traj = np.load(npz)
    acc, x = traj["deck_acceleration"], traj["deck_x"]
    assert acc.shape == (len(traj["t"]), 61) and x[0] == 0.0 and x[-1] == 30.0
    mid = int(np.argmin(np.abs(x - 15.0)))
    dt = float(traj["t"][1] - traj["t"][0])
    assert deck["midspan"]["peak_acceleration"] == pytest.approx(np.abs(acc[:, mid]).max(), rel=1e-12)
    assert deck["peak_acceleration"] == pytest.approx(np.abs(acc).max(), rel=1e-12)
    assert deck["midspan"]["rms_1s_max"] == pytest.approx(max_running_rms(acc[:, mid], dt), rel=1e-9)
    assert 0.0 < deck["peak_acceleration_weighted"] < deck["peak_acceleration"]  # W_k < 1 at 2 Hz
    # the walker's weight is on the deck: it sags
    assert summary["deck_y_min_m"] < -1e-4


def test_simulate_refuses_a_bridge_on_rigid_ground_and_a_soft_beam(capsys):
    from bridgewalk_env.config import default_config_path

    beam = str(default_config_path("bridge", "beam_30m.yaml"))
    code, _, err = run(capsys, "simulate", "--bridge", beam, "--ground", "rigid", "--steps", "1")
    assert code == 2 and "--bridge needs --ground bridge" in err
    code, _, err = run(capsys, "simulate", "--bridge", beam, "--compliance", "100", "--steps", "1")
    assert code == 2 and "compliance must lie in [0.0004, 44.44]" in err


def test_stand_demo_stands_for_five_seconds(capsys):
    """The quiet-standing pose (control/stand.py) held for 5 s, still (it used to topple over
    the heels at 2.2 s: the upright pose put the COM over the heels, and its torques in step D
    let the feet creep)."""
    code, out, _ = run(capsys, "simulate", "--gait", "stand", "--duration", "5", "--json")
    assert code == 0
    summary = json.loads(out)
    assert not summary["fell"]
    assert abs(summary["speed"]) < 1e-6
    assert 0.02 < summary["posture"]["com_ahead_of_ankle"] < 0.07


BEAM = str(default_config_path("bridge", "beam_30m.yaml"))


def test_stand_on_your_bridge_reports_the_mode_with_the_person(capsys, tmp_path):
    """--gait stand on the 30 m beam: the person stands at midspan while the released first mode
    decays; one 75-kg person on its 7500-kg modal mass lowers it by about 0.5 % (added mass,
    f1/√1.01) and a little more as a flexible body; the .npz holds the person and the deck."""
    npz = tmp_path / "stand.npz"
    code, out, _ = run(capsys, "simulate", "--gait", "stand", "--bridge", BEAM, "--duration", "4", "--json",
                       "--save", str(npz))
    assert code == 0
    s = json.loads(out)
    assert s["ground"] == "bridge" and not s["fell"] and s["stand_at_m"] == pytest.approx(15.0)
    mode = s["mode"]
    assert mode["empty"]["frequency"] == pytest.approx(2.0, rel=1e-6)
    assert mode["added_mass"]["frequency"] == pytest.approx(2.0 / np.sqrt(1.01), rel=2e-3)
    assert mode["simulated"]["frequency"] < mode["added_mass"]["frequency"]
    assert mode["simulated"]["frequency"] == pytest.approx(mode["predicted_from_body"]["frequency"], rel=1e-3)
    assert "deck" not in s  # a released mode, not a load's response
    data = np.load(npz)
    assert data["q"].shape == (2000, 9) and data["deck_acceleration"].shape[0] == 2000
    assert np.abs(data["q"][:, 0] - data["q"][0, 0]).max() < 1e-3


@pytest.mark.parametrize("argv, message", [
    (("--stand-at", "40"), r"--stand-at must be on the deck with room for the feet, in \[0.3, 29.7\] m"),
    (("--perturb",), "--perturb is for rigid ground"),
])
def test_stand_on_a_bridge_refuses_bad_input(capsys, argv, message):
    code, _, err = run(capsys, "simulate", "--gait", "stand", "--bridge", BEAM, "--duration", "1", *argv)
    assert code == 2
    assert re.search(message, err), err


def test_stand_at_needs_a_bridge(capsys):
    code, _, err = run(capsys, "simulate", "--gait", "stand", "--stand-at", "3")
    assert code == 2 and "--stand-at needs a bridge" in err

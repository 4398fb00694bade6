"""The footstep plan (eq. 11), the template, inverse dynamics and the footstep cost (eq. 12)."""

import json

import numpy as np
import pytest

from bridgewalk_env.gait.inverse_dynamics import (
    SUPPORT_MIN,
    CostWeights,
    footstep_cost,
    initial_plan,
    inverse_dynamics,
    simulate_plan,
)
from bridgewalk_env.gait.library import load_gait, save_gait
from bridgewalk_env.gait.spline import GaitPlan, plan_eval

GAITS = ("normal", "legs-together")


@pytest.fixture(scope="module", params=GAITS)
def plan(request, body):
    return initial_plan(request.param, body)


LOAD_OPTIONS = ("pad_compression", "force_through_com", "people_load", "share_hold")


def _hand_template(name: str, **options) -> dict:
    """The shipped template's keys without its load options (the heel-pad templates set
    them), plus ``options``: the base the tests of each option start from."""
    import yaml

    from bridgewalk_env.config import default_config_path

    raw = yaml.safe_load(default_config_path("gait", name.replace("-", "_") + ".yaml").read_text())
    return {**{k: v for k, v in raw.items() if k not in LOAD_OPTIONS}, **options}


def test_plan_is_c2_periodic_and_legs_are_half_a_stride_apart(plan):
    T = plan.step_time
    eps = 1e-7
    for d in range(3):  # value, rate, acceleration continuous across the stride wrap
        a = plan.evaluate(2 * T - eps)[d]
        b = plan.evaluate(2 * T + eps)[d]
        np.testing.assert_allclose(a, b, atol=1e-4 * (1 + np.abs(a).max()))
    t = np.linspace(0, 2 * T, 37)
    psi = plan.evaluate(t)[0]
    np.testing.assert_allclose(plan.evaluate(t + T)[0][:, :3], psi[:, 3:], atol=1e-12)  # next step: legs swapped
    np.testing.assert_allclose(plan.evaluate(t + 2 * T)[0], psi, atol=1e-12)


def test_compiled_plan_matches_scipy(plan):
    breaks, coefs = plan.kernel_arrays()
    out = [np.zeros(6) for _ in range(3)]
    for t in np.linspace(-0.3, 3.0, 23):
        plan_eval(t, breaks, coefs, plan.step_time, *out)
        for d in range(3):
            np.testing.assert_allclose(out[d], plan.evaluate(t)[d], atol=1e-10)


def test_template_puts_the_feet_on_the_ground(plan, body):
    """Kinematic template: with the torso on its planned path, the lowest foot point is at
    the ground through the stride, pressed into the heel pad by its load (``pad_compression``:
    at most the cost's penetration allowance, 1.25 x one point's deflection under body
    weight) and never above it by more than the spline-fit error."""
    from bridgewalk_env.gait.inverse_dynamics import penetration_allowance
    from bridgewalk_env.gait.template import load_template, template_angles

    tpl, st = load_template(plan.name)
    tau, _, hip = template_angles(tpl, body, st["step_length"], 120, st["step_time"])
    psi = plan.evaluate(tau * plan.period)[0]
    lowest = []
    for k in range(len(tau)):
        q = np.r_[0.0, 0.0, 0.0, psi[k]]
        hip_now = body.point_position(q, "torso", body.tree.pp[1])
        q[:2] = hip[k] - hip_now
        pos, _ = body.contact_point_states(q, np.zeros(9))
        lowest.append(pos[:, 1].min())
    assert -penetration_allowance(body) < min(lowest) and max(lowest) < 0.005  # m


@pytest.mark.parametrize("name", [pytest.param("normal", marks=pytest.mark.xfail(
    strict=True, reason="known (docs/gait.md, 'Status'): the shipped plan's ankle plantarflexes only to -4.0 deg "
    "in push-off (range: -5 or more; people -11); the closed loop meets Fukuchi's band with no margin")),
    pytest.param("legs-together", marks=pytest.mark.xfail(
        strict=True, reason="known: the heel-pad step-to plan's hip extends to -2.7 deg "
        "(range: -3 or more)"))])
def test_normative_joint_ranges(body, name):
    """Joint angles of the shipped plans lie in the normative ranges of slow walking (DATA.md)."""
    plan = load_gait(name)
    psi = np.degrees(plan.evaluate(np.linspace(0, plan.period, 400))[0][:, :3])
    hip, knee, ankle = psi.T
    assert 15 <= hip.max() <= 40 and -25 <= hip.min() <= -3  # flexion ~20-30, extension ~10
    assert -80 <= knee.min() <= -50 and knee.max() <= 5  # peak swing flexion 60-70
    assert 0 <= ankle.max() <= 25 and -35 <= ankle.min() <= -5  # dorsi ~10, plantar 15-25


def test_inverse_dynamics_realises_the_joint_accelerations(body, rng, random_state):
    """u from inverse dynamics, put into eq. 10 and into the independent eq. 3, gives back ψ̈."""
    for _ in range(5):
        q, qd = random_state()
        psidd = rng.normal(size=6) * 5
        forces = [("foot_r", [0.05, -0.03], rng.normal(size=2) * 300)]
        a_t, u = inverse_dynamics(body, q, qd, psidd, forces)
        np.testing.assert_allclose(body.accelerations(q, qd, u, forces), np.r_[a_t, psidd], atol=1e-9)
        np.testing.assert_allclose(body.accelerations_dae(q, qd, u, forces), np.r_[a_t, psidd], atol=1e-8)


def test_prescribed_simulation_follows_the_plan_and_its_torques_match(plan, body):
    sim = simulate_plan(plan, body, 0.5)
    assert sim["status"] == 0
    psi = plan.evaluate(sim["t"])[0]
    np.testing.assert_allclose(sim["q"][:, 3:], psi, atol=1e-12)
    # the kernel's torque equals the NumPy inverse dynamics at a mid-substep state
    i = len(sim["u"]) // 2
    q, qd = sim["q"][i], sim["qd"][i]
    psidd = plan.evaluate(sim["t"][i])[2]
    a_t, u = inverse_dynamics(body, q, qd, psidd, [
        (seg, body.tree.contact_local[c], sim["grf"][i, c]) for c, seg in enumerate(("foot_r", "foot_r", "foot_l", "foot_l"))])
    np.testing.assert_allclose(sim["u"][i], u, rtol=0.05, atol=3.0)  # substep average vs instant


@pytest.mark.parametrize("name", GAITS)
def test_planned_touchdowns_are_where_the_plan_lands(body, name):
    """The baseline's phase reset jumps the clock to ``plan.touchdowns`` when a foot lands,
    so they must be where the right foot lands under inverse dynamics (the optimiser moves
    the landing away from the template's; a wrong value sets the clock back every step)."""
    plan = load_gait(name)
    sim = simulate_plan(plan, body, 2.0)  # one stride from the plan's start
    load = sim["grf"][:, :2, 1].sum(axis=1) / body.weight
    on = np.flatnonzero((load[:-1] < 0.05) & (load[1:] >= 0.05)) + 1
    landings = (sim["t"][on] / plan.period) % 1.0
    assert len(landings) == len(plan.touchdowns), (landings, plan.touchdowns)
    for phase in landings:
        gap = min(abs((phase - td + 0.5) % 1.0 - 0.5) for td in plan.touchdowns)
        assert gap < 0.01, (landings, plan.touchdowns)


@pytest.mark.parametrize("name, factor", [("normal", 1.5), ("legs-together", 1.0)])
def test_optimised_gait_is_no_worse_than_its_initial_guess(name, factor, body):
    """J of the shipped plan and of its template, both under the weights the plan was
    last optimised with (recorded in its file; both judged over four footsteps). On the
    heel pad the templates start close (docs/gait.md): the normal plan's rounds (DE, then
    Powell polishes under changing weights) take its template's J from 40.3 to under two
    thirds under the last weights (the last two polishes minimised J plus the closed loop's
    force shape, which J does not see: J rose 18.0 → 24.6 there while the closed loop lost its
    extra maxima, test below); the legs-together plan is its template's 32-point fit (a DE
    round from it found nothing better), so J must not rise."""
    plan = load_gait(name)
    weights = CostWeights(**plan.meta["optimisation"]["weights"])
    j0 = footstep_cost(initial_plan(name, body), body, weights)
    j1 = footstep_cost(plan, body, weights)
    assert j1 * factor <= j0 * (1 + 1e-9), (j0, j1)


def test_the_normal_plans_last_polish_lowered_its_closed_loop_term(body):
    """The shipped normal plan's last polish (tools/walker_load/polish_closed.py) minimised J
    plus its closed loop's force-shape term; its record holds the term at the start and at the
    end, and the shipped plan walked by the shipped baseline gives the recorded end term."""

    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.gait.load import plan_load_measures
    from bridgewalk_env.gait.normative import load_normative
    from bridgewalk_env.sim.simulator import WalkSimulator

    plan = load_gait("normal")
    cl = plan.meta["optimisation"]["polish"]["closed_loop"]
    assert cl["term"] < cl["term_start"] and cl["measures"]["extra_maxima"] == 0.0
    gains = load_baseline_gains("normal")
    assert gains.feedforward_double_support == cl["feedforward_double_support"]
    sim = WalkSimulator("normal", body=body)
    sim.reset()
    out = sim.run(cl["footsteps"], record=True)
    assert out["steps_completed"] >= cl["footsteps"]
    tr = out["trajectory"]
    per = int(round(plan.step_time / sim.ctrl_dt))
    k0, n = cl["skip"] * per, (cl["footsteps"] - cl["skip"] - 1) * per
    nm = load_normative()
    m = plan_load_measures(tr["t"][k0:k0 + n + 1] - tr["t"][k0], tr["q"][k0:k0 + n + 1], tr["grf"][k0:k0 + n], body.weight,
                           plan.step_time, cl["footsteps"] - cl["skip"] - 1, reference=(nm.stance_percent, nm.force_mean))
    assert m["extra_maxima"] == 0.0
    # the polish walked the tune's gains; the config holds them to 4 decimals (1e-6 BW here)
    assert m["force_deviation"] == pytest.approx(cl["measures"]["force_deviation"], abs=1e-4)


def test_cost_of_a_plan_through_the_ground_is_large_and_finite(body):
    plan = initial_plan("normal", body)
    bad = plan.with_parameters(plan.parameters + np.r_[np.tile([0.0, 0.8, 0.5], 16), np.zeros(5)])
    j = footstep_cost(bad, body)
    assert np.isfinite(j) and j > 100 * footstep_cost(plan, body)


def test_gait_files_are_checked(tmp_path, body):
    plan = initial_plan("normal", body)
    path = tmp_path / "g.json"
    save_gait(plan, {"J": 1.0}, path)
    back = load_gait(path)
    np.testing.assert_allclose(back.points, plan.points, atol=1e-12)
    assert back.touchdowns == plan.touchdowns
    with pytest.raises(FileNotFoundError, match="missing"):
        load_gait(tmp_path / "none.json")
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ValueError, match=r"bad\.json is corrupt"):
        load_gait(tmp_path / "bad.json")
    data = json.loads(path.read_text())
    data["version"] = 99
    (tmp_path / "v.json").write_text(json.dumps(data))
    with pytest.raises(ValueError, match="version 99"):
        load_gait(tmp_path / "v.json")
    del data["plan"]["phases"]
    data["version"] = 1
    (tmp_path / "i.json").write_text(json.dumps(data))
    with pytest.raises(ValueError, match="incomplete"):
        load_gait(tmp_path / "i.json")


def test_a_gait_made_for_another_foot_is_refused(tmp_path, body):
    """The shipped gaits record the foot they were made on; a simulator whose body has
    another contact law or foot geometry refuses them, naming the file and the keys."""
    import dataclasses

    from bridgewalk_env.gait.library import foot_model
    from bridgewalk_env.human import HumanBody
    from bridgewalk_env.sim.simulator import WalkSimulator

    for name in ("normal", "legs-together"):
        assert load_gait(name).meta["optimisation"]["foot_model"] == foot_model(body)
    WalkSimulator("normal", body=body)  # the foot it was made for
    c = dataclasses.replace(body.config.contact, stiffness=1e5, damping=3000.0, hunt_crossley=0.0)
    paper = HumanBody(dataclasses.replace(body.config, contact=c))  # the paper's linear law
    with pytest.raises(ValueError, match=r"normal\.json was optimised for another foot model: stiffness "
                                         r"40000\.0 \(this body: 100000\.0\), .*hunt_crossley 0\.85"):
        WalkSimulator("normal", body=paper)
    toe = dataclasses.replace(body.config.foot, toe_fraction=0.09)
    with pytest.raises(ValueError, match="toe_fraction"):
        WalkSimulator("legs-together", body=HumanBody(dataclasses.replace(body.config, foot=toe)))
    # a plan built in code carries no record and is not checked
    WalkSimulator(initial_plan("normal", paper), body=paper)


def test_plan_validation():
    with pytest.raises(ValueError, match="step_time"):
        GaitPlan("x", 0.0, np.arange(4) / 4, np.zeros((4, 3)), np.zeros(5))
    with pytest.raises(ValueError, match="phases"):
        GaitPlan("x", 0.5, np.array([0.1, 0.2, 0.3, 0.4]), np.zeros((4, 3)), np.zeros(5))
    with pytest.raises(ValueError, match="points"):
        GaitPlan("x", 0.5, np.arange(4) / 4, np.zeros((4, 2)), np.zeros(5))


def test_tiny_de_run_is_reproducible(body):
    from bridgewalk_env.gait.optimize import DESettings, optimize_gait

    settings = DESettings(maxiter=1, popsize=2, seed=3)
    p1, r1 = optimize_gait("normal", body, settings, progress=False)
    p2, r2 = optimize_gait("normal", body, settings, progress=False)
    np.testing.assert_array_equal(p1.parameters, p2.parameters)
    assert r1["J_optimised"] <= r1["J_initial"] + 1e-12
    assert r1["warnings"] == [] and p1.touchdowns != initial_plan("normal", body).touchdowns  # where it lands
    assert {"J_initial", "J_optimised", "settings", "weights", "evaluations"} <= set(r1)
    from bridgewalk_env.gait.library import foot_model

    assert r1["foot_model"] == foot_model(body)  # the record says which foot it was made on


def test_powell_polish_finds_a_bounded_minimum():
    """The polish (bounded Powell) reaches a quadratic's minimum inside the box, stops on
    the box's face when the minimum lies outside it, keeps to its evaluation budget and
    returns the best point it evaluated."""
    from bridgewalk_env.gait.optimize import _polish

    centre = np.array([0.3, -0.2, 0.1])
    bowl = lambda x: float(np.sum((x - centre) ** 2 * np.array([1.0, 4.0, 9.0])))  # noqa: E731
    x, rec = _polish(bowl, np.zeros(3), [(-1.0, 1.0)] * 3, 400, progress=False)
    np.testing.assert_allclose(x, centre, atol=1e-3)
    assert rec["J_before"] == bowl(np.zeros(3)) and rec["J_after"] == bowl(x) and rec["evaluations"] <= 400
    x, rec = _polish(bowl, np.zeros(3), [(-1.0, 1.0), (0.0, 1.0), (-1.0, 1.0)], 400, progress=False)
    assert 0.0 <= x[1] <= 1e-3 and x[0] == pytest.approx(0.3, abs=1e-3)  # on the face y = 0
    calls = []
    _, rec = _polish(lambda x: calls.append(1) or bowl(x), np.zeros(3), [(-1.0, 1.0)] * 3, 25, progress=False)
    assert len(calls) <= 25 and rec["evaluations"] == len(calls)


def test_polish_alone_improves_a_start_inside_its_box(body):
    """maxiter 0 with a polish: no DE, the start polished; J never rises, the plan stays in
    the box and the record says what ran; maxiter 0 without a polish is refused."""
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.gait.optimize import DESettings, optimize_gait, parameter_bounds

    start = load_gait("normal")
    settings = DESettings(maxiter=0, polish=30, joint_range_deg=0.5)
    plan, rec = optimize_gait("normal", body, settings, start=start, progress=False)
    assert rec["generations"] == 0 and rec["polish"]["evaluations"] <= 30 and rec["evaluations"] == rec["polish"]["evaluations"]
    assert rec["polish"]["J_after"] <= rec["polish"]["J_before"] == pytest.approx(rec["J_start"])
    lo, hi = np.array(parameter_bounds(start, settings)).T
    assert np.all(plan.parameters >= lo - 1e-12) and np.all(plan.parameters <= hi + 1e-12)
    with pytest.raises(ValueError, match="maxiter 0 .* needs polish"):
        DESettings(maxiter=0)
    with pytest.raises(ValueError, match="polish must be >= 0"):
        DESettings(polish=-1)


def test_template_swing_options(body, tmp_path):
    """The swing-lift peak moves to ``lift_peak`` and ``smooth_descent`` lands the ankle
    with no vertical speed; defaults (0.5, straight descent) keep the old template."""
    import yaml

    from bridgewalk_env.config import default_config_path
    from bridgewalk_env.gait.template import _foot_path, load_template

    raw = yaml.safe_load(default_config_path("gait", "normal.yaml").read_text())
    tau = np.linspace(0.6, 1.0, 4001)[1:-1]  # the right leg's swing
    paths = {}
    for name, over in {"old": dict(lift_peak=0.5, smooth_descent=False),
                       "new": dict(lift_peak=0.35, smooth_descent=True)}.items():
        p = tmp_path / f"{name}.yaml"
        p.write_text(yaml.safe_dump({**raw, **over}))
        tpl, st = load_template("normal", p)
        paths[name] = _foot_path(tpl, tau, body, st["step_length"])[0]
    u = (tau - 0.6) / 0.4
    dy = np.gradient(paths["old"][:, 1], tau)
    assert dy[-1] < -0.1  # straight descent: lands moving down (per unit stride phase)
    dy = np.gradient(paths["new"][:, 1], tau)
    assert abs(dy[-1]) < 0.01 * abs(dy).max()  # smooth descent: no vertical speed at touchdown
    # the lift bump peaks at lift_peak: the ankle is highest before mid-swing
    assert u[np.argmax(paths["new"][:, 1])] < 0.45 < u[np.argmax(paths["old"][:, 1])] + 0.1
    bad = tmp_path / "bad.yaml"
    for key, value in (("lift_peak", 1.0), ("bob_scale", -1.0), ("hip_harmonics", 0)):
        bad.write_text(yaml.safe_dump({**raw, key: value}))
        with pytest.raises(ValueError, match=key):
            load_template("normal", bad)


def _normal_template_angles(body):
    from bridgewalk_env.gait.template import load_template, template_angles

    tpl, st = load_template("normal")
    tau, psi, _ = template_angles(tpl, body, st["step_length"], 400, st["step_time"])
    return tau, np.degrees(psi).T


def test_normal_template_flexes_the_knee_in_loading_response(body):
    """The normal template: the knee flexes in loading response by as much as people do
    (Fukuchi 2018 at 15 % of the stride: 16.0 ± 4.3°, mean ± 2 SD 7.4-24.6°), straightens
    by ≥ 5° again in mid-stance; hip flexion at most ≈ 30-35° (DATA.md)."""
    tau, (hip, knee, _) = _normal_template_angles(body)
    lr = knee[tau < 0.2].min()
    assert -24.6 <= lr <= -7.4
    assert knee[(tau > 0.2) & (tau < 0.35)].max() > lr + 5  # extends again in mid-stance
    assert hip.max() <= 35


@pytest.mark.xfail(strict=True, reason="known: the template lands on an 18-deg knee (it puts "
                   "people's mean angles, not their band, on the 0.55-m footstep; the shipped plan was re-posed to the band "
                   "instead: docs/gait.md, 'The knee band')")
def test_normal_template_lands_on_a_nearly_straight_knee(body):
    """People land with the knee ≈ 0-5° flexed (Perry; Fukuchi 2018: 0.8 ± 3.4°)."""
    _, (_, knee, _) = _normal_template_angles(body)
    assert -6 <= knee[0] <= 0  # heel strike at tau = 0


def test_support_term_sees_a_plan_that_unloads_both_feet(body):
    """Lifting the whole body 5 cm at the start puts it in flight: the support term (10-ms
    mean vertical force below 0.3 body weights) and the flight term see it."""
    plan = load_gait("normal")
    up = plan.with_parameters(plan.parameters + np.r_[np.zeros(plan.points.size), 0.05, 0, 0, 0, 0])
    _, terms = footstep_cost(up, body, details=True)
    assert terms["support"] >= (CostWeights().support * SUPPORT_MIN) ** 2  # no load for 10 ms (damping may pull)
    assert terms["flight"] > 0
    with pytest.raises(ValueError, match="footsteps"):
        CostWeights(footsteps=0)


def test_unknown_gait_name_lists_the_shipped_gaits():
    with pytest.raises(ValueError, match="normal, legs-together"):
        load_gait("hopping")
    from bridgewalk_env.envs.bridgewalk import BridgeWalkEnv

    with pytest.raises(ValueError, match="gait must be one of"):
        BridgeWalkEnv(gait="hopping")


def test_a_contact_bounce_is_not_a_landing(body, monkeypatch):
    """plan_landings uses the simulator's heel-strike rule: a foot that leaves the ground
    for less than MIN_SWING_TIME and comes back has not landed again."""
    import bridgewalk_env.gait.inverse_dynamics as ID

    plan = load_gait("normal")
    real = ID.simulate_plan

    def with_bounce(*args, **kwargs):
        sim = real(*args, **kwargs)
        load = sim["grf"][:, :2, 1].sum(axis=1)
        k = int(np.flatnonzero(load > 0.5 * body.weight)[0]) + 100  # 0.1 s into a stance
        sim["grf"][k:k + 20, :2, 1] = 0.0  # 20 ms in the air, then back
        return sim

    monkeypatch.setattr(ID, "simulate_plan", with_bounce)
    assert ID.plan_landings(plan, body) == plan.touchdowns


def test_a_landing_right_after_the_start_is_taken_from_the_second_stride(body, monkeypatch):
    """Both feet count as down when a walk starts, so a foot landing within 0.1 s of the
    plan's start is not seen landing in the first stride; plan_landings takes that phase
    from the second stride, and does not repeat phases the first stride shows."""
    import bridgewalk_env.gait.inverse_dynamics as ID

    plan = load_gait("normal")
    period, dt, land = plan.period, 1e-3, 0.03  # the right foot lands 30 ms after each stride start

    def walk(*args, **kwargs):  # the right foot swings from 0.6 of the stride, the left stays down
        t = np.arange(0.0, 4.0 * period + dt / 2, dt)
        phase = np.mod(t - land, period) / period
        grf = np.zeros((len(t) - 1, 4, 2))
        grf[:, 0, 1] = np.where(phase[:-1] < 0.6 - land / period, 0.5 * body.weight, 0.0)
        grf[:, 2, 1] = 0.5 * body.weight
        return {"t": t, "grf": grf, "status": 0}

    monkeypatch.setattr(ID, "simulate_plan", walk)
    landings = ID.plan_landings(plan, body)
    assert len(landings) == 1 and landings[0] == pytest.approx(land / period, abs=2e-3)
    monkeypatch.undo()
    assert ID.plan_landings(plan, body) == plan.touchdowns  # the first stride's, not repeated


def test_template_hip_speed_swing(body, tmp_path):
    """``speed_swing`` s varies the hip's forward speed as (a/T)(1 − s cos(4π(τ − τ_slow))):
    mean a/T (the hip still advances a per footstep), slowest at ``slow_phase``; s = 0
    keeps the constant speed, and the plan's initial torso speed is the template's."""
    import yaml

    from bridgewalk_env.gait.template import load_template, template_angles, template_plan

    raw = _hand_template("legs-together")
    for s, slow in ((0.0, 0.0), (0.3, 0.1)):
        p = tmp_path / f"s{s}.yaml"
        p.write_text(yaml.safe_dump({**raw, "speed_swing": s, "slow_phase": slow}))
        tpl, st = load_template("legs-together", p)
        n = 720
        tau, _, hip = template_angles(tpl, body, st["step_length"], n)
        stride, a = 2 * st["step_time"], st["step_length"]
        v = np.diff(np.r_[hip[:, 0], hip[0, 0] + 2 * a]) / (stride / n)  # forward differences
        mean = a / st["step_time"]
        assert v.mean() == pytest.approx(mean, rel=1e-9)
        assert v.min() == pytest.approx(mean * (1 - s), rel=1e-3)
        assert v.max() == pytest.approx(mean * (1 + s), rel=1e-3)
        if s:
            slowest = tau[np.argmin(v)] + 0.5 / n
            assert abs((slowest - slow + 0.25) % 0.5 - 0.25) < 2.0 / n  # once per footstep
        plan = template_plan("legs-together", body, p)
        assert plan.torso[2] == pytest.approx(mean * (1 - s * np.cos(4 * np.pi * slow)), rel=1e-3)
    bad = tmp_path / "bad.yaml"
    for key, value in (("speed_swing", 1.0), ("slow_phase", 1.0)):
        bad.write_text(yaml.safe_dump({**raw, key: value}))
        with pytest.raises(ValueError, match=key):
            load_template("legs-together", bad)


def test_template_hip_lead_moves_the_hip_ahead_of_the_feet(body, tmp_path):
    """``hip_lead`` puts the hip that many step lengths ahead of the right foothold at
    phase 0 and shifts the whole hip path by it; unset, the gait's default (legs-together:
    over the feet); outside [-1, 1] it is refused, naming it."""
    import yaml

    from bridgewalk_env.gait.template import load_template, template_angles

    raw = _hand_template("legs-together")
    raw.pop("hip_lead", None)
    hips = {}
    for lead in (None, 0.0, 0.1):
        p = tmp_path / f"lead_{lead}.yaml"
        p.write_text(yaml.safe_dump({**raw, **({} if lead is None else {"hip_lead": lead})}))
        tpl, st = load_template("legs-together", p)
        hips[lead] = template_angles(tpl, body, st["step_length"], 100)[2]
    a = st["step_length"]
    np.testing.assert_allclose(hips[None], hips[0.0])
    assert hips[0.1][0, 0] == pytest.approx(0.1 * a)
    np.testing.assert_allclose(hips[0.1][:, 0] - hips[0.0][:, 0], 0.1 * a, atol=1e-12)
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**raw, "hip_lead": 1.5}))
    with pytest.raises(ValueError, match="hip_lead"):
        load_template("legs-together", bad)


def test_landing_phases_count_a_landing_across_the_strides_wrap_once():
    """A plan walked a little faster than its period lands twice in the second stride's window
    (a 2.0-Hz family anchor of 2026-12-18: at 0.993 and 1.962 s of a 0.986-s stride, none in
    the first; it got both as touchdowns and its walk counted 60 heel strikes in 30
    footsteps): one touchdown, the first. The rest as before: the first stride's landings,
    then a second-stride one only where the first shows none."""
    from bridgewalk_env.gait.inverse_dynamics import landing_phases

    T = 0.986
    assert landing_phases([0.993, 1.962], T) == pytest.approx((0.993 / T - 1.0,))
    assert landing_phases([0.964, 1.962], T) == pytest.approx((0.964 / T,))  # the first stride's
    # two landings of one foot per stride (legs-together: landing and joining), and one only
    # the second stride shows (near the start, unseen in the first); the third stride ignored
    assert landing_phases([0.30, 0.80, T + 0.01, T + 0.30, 2 * T + 0.5], T) == pytest.approx(
        (0.01 / T, 0.30 / T, 0.80 / T))


@pytest.mark.parametrize("name", GAITS)
def test_shipped_plans_keep_their_templates_swings(body, name):
    """Under inverse dynamics each foot of a shipped plan lifts off as often per stride as
    its template swings (legs-together: twice — the joining foot touches down beside the
    other before it leads; normal: once), and the swings term sees a contact bounce."""
    import bridgewalk_env.gait.inverse_dynamics as ID

    plan = load_gait(name)
    sim = simulate_plan(plan, body, 2.0)
    assert ID._swing_count_error(name, sim["grf"], body.weight, 2) == 0
    grf = sim["grf"].copy()
    load = grf[:, :2, 1].sum(axis=1)
    k = int(np.flatnonzero(load > 0.5 * body.weight)[0]) + 100  # 0.1 s into a stance
    grf[k:k + 20, :2, 1] = 0.0  # 20 ms in the air, then back: a bounce
    assert ID._swing_count_error(name, grf, body.weight, 2) == 1


def test_clearance_deficit_counts_swings_that_skim_the_ground():
    """A swing (unloaded >= MIN_SWING_TIME, inside the record) whose lowest foot point over
    the middle of the swing is 1 cm up counts CLEARANCE_MIN - 1 cm; a 2-cm-high dip outside
    that window, a short unloading and a swing cut by the record's end do not count."""
    import bridgewalk_env.gait.inverse_dynamics as ID
    from bridgewalk_env.dynamics.events import MIN_SWING_TIME

    dt, n, weight = 1e-3, 1000, 700.0
    grf = np.zeros((n - 1, 4, 2))
    grf[:, 2:, 1] = weight  # left foot always down
    grf[:, :2, 1] = 0.5 * weight
    pos = np.zeros((n, 4, 2))
    s0, s1 = 100, 400  # right swing: unloaded 100..399 (0.3 s)
    grf[s0:s1, :2, 1] = 0.0
    pos[s0:s1, :2, 1] = 0.05
    pos[s0 + 150:s0 + 160, 1, 1] = 0.01  # toe dips to 1 cm mid-swing
    pos[s0 + 5:s0 + 15, 0, 1] = 0.0  # heel at the ground just after lift-off: outside the window
    short = 600
    grf[short:short + int(0.5 * MIN_SWING_TIME / dt), :2, 1] = 0.0  # a 50-ms unloading
    grf[900:, :2, 1] = 0.0  # a swing the record cuts off
    pos[900:, :2, 1] = 0.0
    assert ID._clearance_deficit(pos, grf, weight, dt) == pytest.approx(ID.CLEARANCE_MIN - 0.01)
    pos[s0 + 150:s0 + 160, 1, 1] = 0.05
    assert ID._clearance_deficit(pos, grf, weight, dt) == 0.0


def test_new_cost_terms_default_off_and_add_their_squares(body):
    """``swings``, ``normative``, ``torso_range`` and ``clearance`` are 0 by default (the
    normal plan was optimised without them; legs-together records its weights); set, J
    grows by exactly the squared term (the torso's pitch range from the plan's
    simulation, computed here); the normative bands hold the normal plan (0) but not the
    same plan with its hip angles scaled 1.6x (flexion past 40 deg) far less."""
    plan = load_gait("normal")
    j0, t0 = footstep_cost(plan, body, details=True)
    assert all(t0[k] == 0.0 for k in ("swings", "normative", "torso_range", "clearance"))
    # the heel-pad plan's ankle stops 1 deg short of the band's -5 deg plantarflexion
    # (test_normative_joint_ranges): a term that enters squared (weight 20 adds 4x weight 10's)
    j10, j20 = (footstep_cost(plan, body, CostWeights(normative=w)) for w in (10.0, 20.0))
    assert j20 - j0 == pytest.approx(4.0 * (j10 - j0), rel=1e-9) and j20 > j0
    points = plan.points.copy()
    points[:, 0] *= 1.6  # the hip (column 0 of the supporting points)
    wide = plan.with_parameters(np.concatenate([points.ravel(), plan.torso]))
    assert np.degrees(wide.evaluate(np.linspace(0, wide.period, 200))[0][:, 0]).max() > 40
    assert footstep_cost(wide, body, CostWeights(normative=20.0)) > footstep_cost(wide, body) + 10.0 * (j20 - j0)
    j1, t1 = footstep_cost(plan, body, CostWeights(torso_range=10.0), details=True)
    phi = simulate_plan(plan, body, 2.0)["q"][:, 2]
    assert j1 - j0 == pytest.approx((10.0 * np.ptp(phi)) ** 2, rel=1e-9)


def test_penetration_allowance_follows_the_contact_stiffness(body):
    """1 cm on the paper's stiff contact; 1.25 x one point's deflection under body weight on
    the shipped heel pad, and the cost's penetration term counts only beyond it."""
    import dataclasses

    from bridgewalk_env.gait.inverse_dynamics import penetration_allowance
    from bridgewalk_env.human import HumanBody

    paper = dataclasses.replace(body.config.contact, stiffness=1e5, damping=3000.0, hunt_crossley=0.0)
    assert penetration_allowance(HumanBody(dataclasses.replace(body.config, contact=paper))) == 0.01
    assert body.config.contact.stiffness == 4e4
    assert penetration_allowance(body) == pytest.approx(1.25 * body.weight / 4e4)
    plan = initial_plan("normal", body)
    _, t = footstep_cost(plan, body, CostWeights(), details=True)
    assert t["penetration"] == pytest.approx((100.0 * max(0.0, t["deepest_m"] - penetration_allowance(body))) ** 2)


def test_template_pad_compression_sinks_the_feet_by_their_share_of_the_load(body, tmp_path):
    """``pad_compression``: the stance feet's contact springs, at the depths the template's
    own joint angles and hip path put them (the kernel's contact kinematics, not the
    template's foot geometry), carry M (g + ÿ_COM) of that path between them (COM by the
    body's own mass distribution, band-limited as the template's load); the shares of the
    two feet sum to 1, stay in [0, 1] and move without jumps; off, the feet sit on the
    surface (the hand-shaped template of the paper foot)."""
    import yaml

    from bridgewalk_env.gait.template import _stance_shares, load_template, template_angles
    from bridgewalk_env.gait.template_load import LOAD_HARMONICS, sole_depth

    raw = _hand_template("normal")
    p = tmp_path / "pad.yaml"
    p.write_text(yaml.safe_dump({**raw, "pad_compression": True}))
    tpl, st = load_template("normal", p)
    n = 400
    with pytest.raises(ValueError, match="step_time"):
        template_angles(tpl, body, st["step_length"], n)
    tau, psi, hip = template_angles(tpl, body, st["step_length"], n, st["step_time"])
    share = _stance_shares(tpl, tau)
    np.testing.assert_allclose(share.sum(axis=1), 1.0, atol=1e-12)  # stance 0.6: a foot is always down
    assert share.min() >= 0.0 and share.max() <= 1.0 and np.abs(np.diff(share, axis=0)).max() < 0.05
    # the whole pose at each phase: torso upright at the hip path, both legs (left = +half a stride)
    k = body.config.contact.stiffness
    q = np.zeros((n, 9))
    q[:, 3:6], q[:, 6:9] = psi, np.roll(psi, -n // 2, axis=0)
    springs, com = np.zeros(n), np.zeros(n)
    for i in range(n):
        hip_now = body.point_position(q[i], "torso", body.tree.pp[1])
        q[i, :2] = hip[i] - hip_now
        pos, _ = body.contact_point_states(q[i], np.zeros(9))
        springs[i] = k * np.maximum(0.0, -pos[:, 1]).sum()
        com[i] = body.center_of_mass(q[i])[0][1]
    spec = np.fft.rfft(com)
    spec[LOAD_HARMONICS + 1:] = 0.0
    omega = 2 * np.pi * np.fft.rfftfreq(n, d=2 * st["step_time"] / n)
    load = body.total_mass * (body.gravity + np.fft.irfft(-(omega**2) * spec, n))
    np.testing.assert_allclose(springs, load, atol=0.02 * body.weight)
    assert np.ptp(load) > 0.2 * body.weight  # the check means something: the load varies
    # the depth law: one point while the other is higher than load / k, both beyond; continuous
    length = 0.2
    assert sole_depth(np.array([700.0]), np.array([0.0]), k, length)[0] == pytest.approx(350.0 / k)
    tilt = np.radians(10.0)
    assert sole_depth(np.array([100.0]), np.array([tilt]), k, length)[0] == pytest.approx(100.0 / k)
    edge = k * length * np.sin(tilt)
    lo, hi = sole_depth(np.array([edge * (1 - 1e-9), edge * (1 + 1e-9)]), np.array([tilt, tilt]), k, length)
    assert hi == pytest.approx(lo, rel=1e-6)
    # off, the feet sit on the surface: other joint angles
    off = tmp_path / "off.yaml"
    off.write_text(yaml.safe_dump(raw))
    tau0, psi0, hip0 = template_angles(load_template("normal", off)[0], body, st["step_length"], n)
    assert np.abs(psi0 - psi).max() > 1e-4


def test_com_path_through_the_centre_of_pressure_closed_forms():
    """ẍ = λ (x − p) + e, periodic up to the advance: a centre of pressure moving at constant
    speed is followed exactly (ẍ = 0); a sinusoid about that ramp gives x − ramp =
    λ A sin ωt / (λ + ω̃²) with ω̃² the central difference's 4 sin²(ωh/2) / h²; a constant
    extra acceleration e (the legs' spin pushing forward) keeps the COM e / λ behind the
    ramp. The option needs the feet's loads: without ``pad_compression`` it is refused."""
    from bridgewalk_env.gait.template_load import com_x_through_cop

    n, period, advance, lam = 400, 1.1, 1.1, 12.0
    t = np.arange(n) * period / n
    ramp = advance * t / period
    np.testing.assert_allclose(com_x_through_cop(np.full(n, lam * 0.9), ramp, np.full(n, 0.9), advance, period),
                               ramp, atol=1e-12)
    w, h = 2 * np.pi * 2 / period, period / n
    w2 = 4 * np.sin(w * h / 2) ** 2 / h**2
    x = com_x_through_cop(np.full(n, lam), ramp + 0.03 * np.sin(w * t), np.ones(n), advance, period)
    np.testing.assert_allclose(x - ramp, lam * 0.03 * np.sin(w * t) / (lam + w2), atol=1e-12)
    x = com_x_through_cop(np.full(n, lam), ramp, np.ones(n), advance, period, extra=np.full(n, 0.6))
    np.testing.assert_allclose(x - ramp, -0.6 / lam, atol=1e-12)  # x'' = 0 = lam (x - p) + e


def test_force_through_com_needs_pad_compression(tmp_path):
    import yaml

    from bridgewalk_env.gait.template import load_template

    raw = _hand_template("normal")
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump({**raw, "force_through_com": True}))
    with pytest.raises(ValueError, match="force_through_com needs pad_compression"):
        load_template("normal", p)


def test_template_angular_momentum_against_finite_differences(body, tmp_path):
    """The whole body's angular momentum about its COM over the template's stride against
    Σ I φ̇ + m (r × v) with every segment's angle, position and velocity taken by finite
    differences of the poses themselves (not of the joint angles): both are second-order
    in the step, so their (median) difference falls ≈ 4× when the step halves (the largest
    sits at the swing path's one kink, τ ≈ 0.95, and shrinks slower)."""
    import yaml

    from bridgewalk_env.gait.template import _angular_momentum, _foot_path, _pose, load_template

    path = tmp_path / "hand.yaml"  # feet on the surface: the poses are _foot_path's
    path.write_text(yaml.safe_dump(_hand_template("normal")))
    tpl, st = load_template("normal", path)
    a, period = st["step_length"], 2 * st["step_time"]
    m = body.tree.mass

    def discrepancy(n):
        from bridgewalk_env.gait.template import template_angles

        tau, psi, hip = template_angles(tpl, body, a, n)
        feet = [_foot_path(tpl, tau, body, a), _foot_path(tpl, tau + 0.5, body, a)]
        feet[1][0][:, 0] -= a
        spin = _angular_momentum(body, hip, [f[0] for f in feet], [f[1] for f in feet], 2 * a, period)
        kin = [body._kin(qi) for qi in _pose(body, hip, [f[0] for f in feet], [f[1] for f in feet])]
        pos, phi = np.array([k["pos"] for k in kin]), np.array([k["phi"] for k in kin])
        dt = period / n
        expect = []
        for i in range(1, n - 1):  # inside the stride: no wrap needed
            v = (pos[i + 1] - pos[i - 1]) / (2 * dt)
            phid = (phi[i + 1] - phi[i - 1]) / (2 * dt)
            r, vr = pos[i] - m @ pos[i] / m.sum(), v - m @ v / m.sum()
            expect.append(body.tree.inertia @ phid + m @ (r[:, 0] * vr[:, 1] - r[:, 1] * vr[:, 0]))
        d = np.abs(spin[1:-1] - np.array(expect))
        return d.max(), np.median(d), np.abs(expect).max()

    worst, d1, scale = discrepancy(400)
    _, d2, _ = discrepancy(800)
    assert scale > 1.0  # the legs' swing gives the body a real angular momentum, N m s
    assert worst < 0.01 * scale and d1 < 1e-4 * scale and d2 < d1 / 3.0


def test_share_hold_keeps_both_feet_at_half_the_load(body, tmp_path):
    """``share_hold`` h: over the middle h of each double support both feet carry half the
    load; the handover stays continuous and sums to 1; h = 0 is the single smoothstep; a
    foot that only taps the ground carries ½ sin² over its tap; outside [0, 0.8] h is
    refused, naming it."""
    import yaml

    from bridgewalk_env.gait.template import _stance_shares, load_template
    from bridgewalk_env.gait.template_load import smoothstep

    raw = _hand_template("legs-together", swings=[[0.04, 0.22, 1.0], [0.82, 1.0, 1.0]])  # the phases below
    tau = np.arange(2000) / 2000
    shares = {}
    for hold in (0.0, 0.5):
        p = tmp_path / f"h{hold}.yaml"
        p.write_text(yaml.safe_dump({**raw, "pad_compression": True, "share_hold": hold}))
        shares[hold] = _stance_shares(load_template("legs-together", p)[0], tau)
    for s in shares.values():
        np.testing.assert_allclose(s.sum(axis=1), 1.0, atol=1e-12)
        assert np.abs(np.diff(s, axis=0)).max() < 0.05
    # the right foot's feet-together double support: it lands at 0.22 and the left lifts at 0.32
    inside = (tau > 0.22) & (tau < 0.32)
    u = (tau[inside] - 0.22) / 0.10
    np.testing.assert_allclose(shares[0.0][inside, 0], smoothstep(u), atol=1e-9)
    middle = inside & (np.abs(tau - 0.27) < 0.025)  # the middle half of it
    np.testing.assert_allclose(shares[0.5][middle], 0.5, atol=1e-12)
    assert (np.abs(shares[0.0][middle, 0] - 0.5) > 0.05).any()
    # the left foot's tap (it lands at 0.50 and lifts again at 0.54): its load rises to ½ and falls
    tap = (tau > 0.50) & (tau < 0.54)
    assert shares[0.0][tap, 1].max() == pytest.approx(0.5, abs=1e-3)
    assert shares[0.0][tap, 1][[0, -1]].max() < 0.01
    # with the hold the tapping foot carries half over the middle half of its tap, still
    # rising from and falling to 0 (continuous)
    tap_middle = np.abs(tau - 0.52) < 0.01 - 1e-9
    np.testing.assert_allclose(shares[0.5][tap_middle, 1], 0.5, atol=1e-12)
    assert shares[0.5][tap, 1][[0, -1]].max() < 0.01
    assert (shares[0.5][tap, 1] >= 0.3).mean() > (shares[0.0][tap, 1] >= 0.3).mean() + 0.15
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**raw, "share_hold": 0.9}))
    with pytest.raises(ValueError, match="share_hold"):
        load_template("legs-together", bad)


def test_people_load_puts_people_s_force_under_the_feet(body, tmp_path):
    """``people_load``: on the template's own poses (COM by the body's mass distribution,
    band-limited as the template's load), M (g + ÿ_COM) is people's summed per-foot force
    (the normative curve on each foot's stance, scaled to a mean of one body weight), and
    each foot's contact springs, at the depths its joint angles realise (the kernel's
    contact kinematics), carry that foot's share of it; the bob's double integral against
    a closed form; the option needs pad_compression and a gait of one swing per stride."""
    import yaml

    from bridgewalk_env.config import default_config_path
    from bridgewalk_env.gait.template import load_template, template_angles
    from bridgewalk_env.gait.template_load import LOAD_HARMONICS, people_bob, people_forces

    raw = _hand_template("normal")
    p = tmp_path / "people.yaml"
    p.write_text(yaml.safe_dump({**raw, "pad_compression": True, "force_through_com": True, "people_load": True}))
    tpl, st = load_template("normal", p)
    n = 400
    tau, psi, hip = template_angles(tpl, body, st["step_length"], n, st["step_time"])
    people = people_forces(tpl, tau)  # (n, 2) body weights
    assert people[:, 0].max() > 1.0 and (people > 0.05).all(axis=1).mean() > 0.15  # an M-shape, double support
    k = body.config.contact.stiffness
    q = np.zeros((n, 9))
    q[:, 3:6], q[:, 6:9] = psi, np.roll(psi, -n // 2, axis=0)
    springs, com = np.zeros((n, 2)), np.zeros(n)
    for i in range(n):
        q[i, :2] = hip[i] - body.point_position(q[i], "torso", body.tree.pp[1])
        pos, _ = body.contact_point_states(q[i], np.zeros(9))
        springs[i] = k * np.maximum(0.0, -pos[:, 1]).reshape(2, 2).sum(axis=1)
        com[i] = body.center_of_mass(q[i])[0][1]
    omega = 2 * np.pi * np.fft.rfftfreq(n, d=2 * st["step_time"] / n)

    def band(x):
        spec = np.fft.rfft(x)
        spec[LOAD_HARMONICS + 1:] = 0.0
        return np.fft.irfft(spec, n)

    load = body.total_mass * (body.gravity + band(np.fft.irfft(-(omega**2) * np.fft.rfft(com), n)))
    total = people.sum(axis=1)
    np.testing.assert_allclose(load, body.weight * band(total / total.mean()), atol=0.02 * body.weight)
    np.testing.assert_allclose(springs.sum(axis=1), load, atol=0.02 * body.weight)
    np.testing.assert_allclose(springs, load[:, None] * people / total[:, None], atol=0.02 * body.weight)
    # the double integral: F = 1 + A cos(2 pi j t / P) moves the body by -g A cos(...) / (2 pi j / P)^2
    period, j, amp = 1.1, 3, 0.2
    t = np.arange(n) * period / n
    w = 2 * np.pi * j / period
    np.testing.assert_allclose(people_bob(1.0 + amp * np.cos(w * t), 9.81, period), -9.81 * amp * np.cos(w * t) / w**2,
                               atol=1e-12)
    p.write_text(yaml.safe_dump({**raw, "people_load": True}))
    with pytest.raises(ValueError, match="people_load needs pad_compression"):
        load_template("normal", p)
    lt = yaml.safe_load(default_config_path("gait", "legs_together.yaml").read_text())
    p.write_text(yaml.safe_dump({**lt, "pad_compression": True, "people_load": True}))
    with pytest.raises(ValueError, match="people_load needs one swing per stride"):
        load_template("legs-together", p)

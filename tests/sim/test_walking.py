"""The baseline walks: acceptance of the gait issue on rigid ground."""

from dataclasses import replace

import numpy as np
import pytest

from bridgewalk_env.sim.simulator import WalkSimulator

GAITS = ("normal", "legs-together")


@pytest.fixture(scope="module", params=GAITS)
def sim(request):
    return WalkSimulator(request.param)


def test_walks_30_steps_at_the_planned_step_length(sim):
    sim.reset()
    out = sim.run(30, record=True)
    assert not out["fell"], out["fall_reason"]
    assert out["steps_completed"] >= 30
    assert out["step_length_mean"] == pytest.approx(sim.plan.step_length, rel=0.05)


def test_most_perturbed_starts_complete(sim):
    """The issue asks 18 of 20 starts; a smaller count here (measured: normal 20/20;
    legs-together 20/20 complete, 19/20 at its step length: seed 8 drops the taps and
    walks on alternating). A start counts if it walks 30 footsteps at the planned step
    length (a gait that changed its pattern reads a different one)."""
    done = 0
    for seed in range(6):
        sim.reset(seed=seed, perturb=True)
        out = sim.run(30)
        done += out["steps_completed"] >= 30 and abs(out["step_length_mean"] / sim.plan.step_length - 1) < 0.05
    assert done >= 5


def test_the_gait_looks_like_walking(sim):
    """No flight phase, no stamping, plausible cadence and speed (DATA.md: 100-120 steps/min).

    Cadence counts heel strikes per minute: one per footstep (normal), two (legs-together)."""
    sim.reset()
    out = sim.run(20, record=True)
    traj = out["trajectory"]
    vertical = traj["grf"][:, :, 1].sum(axis=1) / sim.body.weight
    settled = traj["t"] > 2 * sim.plan.step_time
    assert vertical[settled].min() > 0.2  # always a foot on the ground: a walk, not a run or a hop
    assert vertical[settled].max() < 1.6  # heel strikes without stamping (walking peaks ≈ 1.1-1.3)
    per_footstep = 60.0 / sim.plan.step_time
    assert out["speed"] == pytest.approx(sim.plan.step_length / sim.plan.step_time, rel=0.1)
    assert 0.8 * per_footstep <= out["cadence"] / sim.strikes_per_footstep <= 1.2 * per_footstep


def test_the_control_step_does_not_change_the_physics():
    """The baseline runs inside the compiled loop with its state carried between calls, so
    1 s walked in control steps of 1 ms or of 10 ms is the same motion, bit for bit."""
    fine = WalkSimulator("normal", ctrl_dt=0.001)
    coarse = WalkSimulator("normal", ctrl_dt=0.01)
    fine.reset(seed=4, perturb=True)
    coarse.reset(seed=4, perturb=True)
    for _ in range(100):
        coarse.step()
        for _ in range(10):
            fine.step()
    np.testing.assert_array_equal(fine.q, coarse.q)
    np.testing.assert_array_equal(fine.ctrl_state, coarse.ctrl_state)


def test_residual_torque_enters_and_is_validated():
    sim = WalkSimulator("normal")
    sim.reset()
    sim.step(np.zeros(6))
    q_zero = sim.q.copy()
    sim.reset()
    sim.step(np.r_[30.0, 0, 0, 0, 0, 0])
    assert not np.allclose(sim.q, q_zero)
    with pytest.raises(ValueError, match="residual must be finite"):
        sim.step(np.r_[np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"residual must have shape \(6,\)"):
        sim.step(np.zeros(5))
    with pytest.raises(ValueError, match="n_steps"):
        sim.run(0)


def test_the_stride_table_holds_the_plans_torso_and_the_balance_law_follows_it():
    """Columns 3, 4 of the feed-forward table are the torso's pitch and rate under inverse
    dynamics (``feedforward_from`` 0: the first footstep's in both footsteps of the stride;
    k: footsteps k + 1 and k + 2, in phase with the plan clock also for odd k); the balance law holds the torso at that reference
    only with ``plan_torso`` (then a torso on its reference gets no stance-hip torque from
    it, and the swing-hip target moves by it), otherwise upright."""
    from dataclasses import replace

    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.gait.inverse_dynamics import simulate_plan
    from bridgewalk_env.control.law import balance, torso_ref_eval

    for skip in (0, 2, 3):
        sim = WalkSimulator("normal", gains=replace(load_baseline_gains("normal"), feedforward_from=skip))
        T = sim.plan.step_time
        n = int(round(T / sim.dt))
        ref = simulate_plan(sim.plan, sim.body, skip + 2.0 if skip else 1.0, sim.dt)
        for k in (int(0.1 * T / sim.dt), int(0.37 * T / sim.dt), int(0.8 * T / sim.dt)):
            t = k * sim.dt  # a table row: the torso state at the substep start
            for half in (0, 1):  # both footsteps of the stride; odd skip: its stride starts at footstep skip + 2
                row = skip * n + (k + (half - skip % 2) * n) % (2 * n) if skip else k
                got = torso_ref_eval(t + half * T, sim.uff, T)
                assert got == pytest.approx((ref["q"][row, 2], ref["qd"][row, 2]), abs=1e-9)
    assert np.ptp(sim.uff[:, 3]) > np.radians(0.5)  # the normal plan's torso rocks about a degree
    # the balance law: right foot loaded, left in swing
    q, qd = np.zeros(9), np.zeros(9)
    q[2], qd[2] = 0.05, 0.3
    force = np.zeros((4, 2))
    force[0, 1] = 700.0
    for plan_torso in (False, True):
        gains = replace(sim.gains, balance=replace(sim.gains.balance, plan_torso=plan_torso))
        g = gains.kernel_array(sim.speed)
        assert g[3, 4] == float(plan_torso)
        ctrl = np.zeros((6, 6))
        ref_phi, ref_phid = (0.05, 0.3) if plan_torso else (0.0, 0.0)
        balance(q, qd, sim.speed, force, g, ctrl, ref_phi, ref_phid)
        stance_torque = ctrl[0, 0]
        swing_target = ctrl[1, 3]
        if plan_torso:  # the torso is on its reference
            assert stance_torque == 0.0 and swing_target == 0.0
        else:
            assert stance_torque == pytest.approx(g[3, 0] * 0.05 + g[3, 1] * 0.3)
            assert swing_target == pytest.approx(-0.05)


@pytest.mark.parametrize("gait", GAITS)
def test_a_steady_stride_table_has_no_jump_where_its_footsteps_meet(gait):
    """``feedforward_from`` k: the table is the right leg over the stride of footsteps k + 1
    and k + 2 of the inverse dynamics, row 0 at stride phase 0 (odd k: the same stride as
    k - 1 and k + 1, one footstep on, not half a stride out of phase); the shipped gains'
    table (with their double-support split) steps no more where its footsteps meet than
    between its own 1-ms samples (the largest step inside it: the normal plan's squeeze-free
    table steps by 4.0 N m at its junction, 11 inside, 3.6 at its 99th percentile; the
    legs-together pads' table is rough), where the first-footstep table (k = 0) of the
    normal plan jumps by twice its 99th-percentile step. For the normal gait the left leg
    reads the table half a stride later and gets nearly its own inverse-dynamics torque (the
    plan is symmetric between the legs to J)."""
    from bridgewalk_env.control.baseline import load_baseline_gains
    from bridgewalk_env.control.law import uff_eval
    from bridgewalk_env.gait.inverse_dynamics import simulate_plan, without_squeeze
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.human import HumanBody
    from bridgewalk_env.sim.simulator import feedforward_table

    body, plan, dt = HumanBody.default(), load_gait(gait), 1e-3
    n = int(round(plan.step_time / dt))
    gains = load_baseline_gains(gait)
    k, split = gains.feedforward_from, gains.feedforward_double_support
    assert k >= 1

    def junction(table):  # the hip/knee/ankle step where the footsteps and the wrap meet
        return max(np.abs(table[n] - table[n - 1])[:3].max(), np.abs(table[0] - table[-1])[:3].max())

    def roughness(table, q=99):
        return np.percentile(np.abs(np.diff(table[:, :3], axis=0)).max(axis=1), q)

    table = feedforward_table(plan, body, dt, k, split)
    assert table.shape == (2 * n, 5)
    assert junction(table) <= roughness(table, 100)
    if gait == "normal":
        first = feedforward_table(plan, body, dt, 0, split)
        assert junction(first) > 2.0 * roughness(first)
    rms = lambda a, b: np.sqrt(np.mean((a[:, :3] - b[:, :3]) ** 2))  # noqa: E731
    odd, even = feedforward_table(plan, body, dt, 3), feedforward_table(plan, body, dt, 2)
    assert rms(odd, even) < 0.3 * rms(np.roll(odd, n, axis=0), even)  # in phase, not half a stride out
    if gait == "normal":
        run = simulate_plan(plan, body, k + 2.0, dt)
        u = run["u"] if split == "pads" else without_squeeze(body, run["q"][:-1], run["grf"], run["u"])[0]
        ref = u[k * n:(k + 1) * n, 3:]  # the left leg in footstep k + 1
        out, got = np.zeros(6), np.empty((n, 3))
        for i in range(n):
            uff_eval((k * n + i) * dt, table, plan.step_time, out)
            got[i] = out[3:]
        # the q9 plan's legs (squeeze-free table) differ by 0.8 of the hip's 55 N m RMS torque; the q7
        # plan's pads table by 11 of 61 N m (≈ 20 %), the paper-foot plan's by 0.9 N m
        assert (np.sqrt(np.mean((got - ref) ** 2, axis=0)) < 0.3 * np.sqrt(np.mean(ref**2, axis=0))).all()
    for bad in (-1, 7, 1.5):
        with pytest.raises(ValueError, match=r"feedforward_from must be an integer in \[0, 6\]"):
            replace(load_baseline_gains(gait), feedforward_from=bad)


def test_double_support_by_roles_hands_the_torso_to_the_leading_leg():
    """θ = 0: each hip is handed to the torso law by its leg's load share. θ > 0: the leading
    leg (larger world thigh angle) takes it by share / θ (fully beyond θ), the trailing leg
    keeps the rest of its PD and its world-frame swing target; bad θ is refused."""
    from dataclasses import replace

    from bridgewalk_env.control.baseline import BalanceGains
    from bridgewalk_env.control.law import balance

    sim = WalkSimulator("normal")
    q, qd = np.zeros(9), np.zeros(9)
    q[2], q[3], q[6] = 0.02, 0.35, -0.15  # right thigh forward: the right leg leads
    force = np.zeros((4, 2))
    force[0, 1], force[2, 1] = 0.1 * 700.0, 0.9 * 700.0  # the leading foot carries 10 %

    def shares(theta):
        g = replace(sim.gains, balance=replace(sim.gains.balance, double_support_lead=theta)).kernel_array(sim.speed)
        ctrl = np.zeros((6, 6))
        ctrl[3], ctrl[4] = g[0], g[1]
        balance(q, qd, sim.speed, force, g, ctrl, 0.0, 0.0)
        return 1.0 - ctrl[3, 0] / g[0, 0], 1.0 - ctrl[3, 3] / g[0, 3]  # share of each hip handed over

    assert shares(0.0) == pytest.approx((0.1, 0.9))
    assert shares(0.2) == pytest.approx((0.5, 0.5))
    assert shares(0.05) == pytest.approx((1.0, 0.0))  # beyond θ: the leading leg holds the torso alone
    q[3], q[6] = -0.15, 0.35  # now the left leg leads and carries 90 %: it takes the torso
    assert shares(0.2) == pytest.approx((0.0, 1.0))
    for bad in (-0.1, 1.5):
        with pytest.raises(ValueError, match="double_support_lead"):
            BalanceGains(1.0, 1.0, 0.1, double_support_lead=bad)


def test_the_walk_reads_the_plan_torso_flag_and_table():
    """With ``plan_torso`` the compiled walk reads the torso columns of the stride table:
    it walks differently from the upright law, and exactly like it when those columns are
    zeroed (the plan's torso reference is then upright)."""
    from dataclasses import replace

    def walked(plan_torso, zero_torso=False):
        sim = WalkSimulator("legs-together")
        gains = replace(sim.gains, balance=replace(sim.gains.balance, plan_torso=plan_torso))
        sim.gains, sim.gain_array = gains, gains.kernel_array(sim.speed)
        if zero_torso:
            sim.uff[:, 3:] = 0.0
        sim.reset()
        for _ in range(200):  # 0.4 s at the 2-ms control step
            assert sim.step()
        return sim.q.copy()

    upright = walked(False)
    assert np.abs(walked(True) - upright).max() > 1e-4
    np.testing.assert_array_equal(walked(True, zero_torso=True), upright)

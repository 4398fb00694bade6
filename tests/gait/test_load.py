"""The walking-load measures against synthetic walks whose answers are known by construction,
and the normative data against the sources' printed values."""

import math

import numpy as np
import pytest
from scipy import optimize

from bridgewalk_env.gait.load import (band_coverage, force_shape, gait_load, kerr_dlf1, stride_angles,
                                               strides, young_dlf)
from bridgewalk_env.gait.normative import load_normative

W = 736.0  # N
DT = 0.01


def _walk(stance=0.62, stride_time=1.1, n_strides=10, bob=0.04, shape=None):
    """Two feet alternating half a stride apart, each loaded for ``stance`` of the stride
    with force ``shape(u)`` (BW), on 10-ms samples; the torso bobs by ``bob`` (m, peak to
    peak) once per footstep."""
    shape = shape or (lambda u: 1.1 * np.sin(np.pi * u) + 0.0 * u)
    t = np.arange(0.0, n_strides * stride_time, DT)
    grf = np.zeros((t.size, 2, 2))
    for f in (0, 1):
        phase = ((t - f * 0.5 * stride_time) % stride_time) / stride_time  # 0 at this foot's landing
        on = phase < stance
        u = np.where(on, phase / stance, 0.0)
        grf[:, f, 1] = np.where(on, shape(u) * W, 0.0)
    q = np.zeros((t.size, 9))
    q[:, 1] = 1.0 - 0.5 * bob * np.cos(2 * np.pi * t / (0.5 * stride_time) - 2 * np.pi * (0.5 * stance) / 0.5)
    return t, q, grf


def test_timing_of_a_walk_with_known_stance_and_double_support():
    t, q, grf = _walk(stance=0.62, stride_time=1.1)
    st = strides(t, grf, W)
    assert len(st) >= 16
    for s in st:
        # the force rises through 5 % BW one sample after the nominal landing: 10-ms resolution
        assert s.duration == pytest.approx(1.1, abs=DT + 1e-9)
        assert s.stance_fraction == pytest.approx(0.62, abs=2 * DT / 1.1)
        assert s.initial_double_support == pytest.approx(0.12, abs=2 * DT / 1.1)
        assert s.terminal_double_support == pytest.approx(0.12, abs=2 * DT / 1.1)


def test_a_hopping_walker_has_no_double_support():
    st = strides(*_walk(stance=0.45)[::2], W)
    assert all(s.initial_double_support == 0.0 and s.terminal_double_support == 0.0 for s in st)
    assert all(s.stance_fraction == pytest.approx(0.45, abs=2 * DT / 1.1) for s in st)


def test_force_shape_of_an_m_and_of_a_ringing_force():
    u = np.linspace(0.0, 1.0, 201)
    m = np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2) / 1.0
    shape = force_shape(m)
    k1, k2 = int(np.argmax(m[:101])), 100 + int(np.argmax(m[100:]))
    assert shape["peak1"] == pytest.approx(m[k1]) and shape["peak1_at"] == pytest.approx(100 * u[k1])
    assert shape["peak2"] == pytest.approx(m[k2]) and shape["peak2_at"] == pytest.approx(100 * u[k2])
    assert shape["trough"] == pytest.approx(m[100]) and shape["trough_at"] == pytest.approx(50.0)
    assert shape["n_maxima"] == 2
    ringing = m + 0.05 * np.sin(2 * np.pi * 8 * u)  # a 15 Hz ripple over a 0.55 s stance
    assert force_shape(ringing)["n_maxima"] > 2
    assert force_shape(m + 0.005 * np.sin(2 * np.pi * 8 * u))["n_maxima"] == 2  # below the prominence


def test_total_force_harmonics_against_an_independent_fft():
    """The sum of two feet's forces over whole strides: DLFs by the least-squares fit equal
    the FFT amplitudes at the pacing harmonics over an integer number of periods."""
    t, q, grf = _walk(stance=0.62, stride_time=1.0, n_strides=14,
                      shape=lambda u: np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2))
    rep = gait_load(t, q, grf, W, skip_footsteps=4)
    f_p = rep.total_force["pacing_frequency"]
    assert f_p == pytest.approx(2.0, rel=1e-9)
    total = grf[:, :, 1].sum(axis=1)
    i0 = int(np.argmax(t >= 2.0))  # a whole number of strides from a landing, by construction
    seg = total[i0:i0 + 1000]  # 10 s = 20 pacing periods
    spec = np.fft.rfft(seg) / seg.size
    mean = spec[0].real
    for i, dlf in enumerate(rep.total_force["dlf"][:4], start=1):
        assert dlf == pytest.approx(2 * abs(spec[20 * i]) / W, abs=5e-3)
    assert rep.total_force["mean_bw"] == pytest.approx(mean / W, rel=5e-3)


def test_torso_bob_once_per_footstep():
    t, q, grf = _walk(stance=0.62, bob=0.04)
    rep = gait_load(t, q, grf, W)
    assert rep.torso_bob["range_mean"] == pytest.approx(0.04, abs=1e-3)
    assert rep.torso_bob["maxima_per_footstep"] == pytest.approx(1.0, abs=0.2)
    q2 = q.copy()
    q2[:, 1] = 1.0 + 0.01 * np.cos(2 * np.pi * t / 0.275)  # two bumps per footstep (0.55 s)
    assert gait_load(t, q2, grf, W).torso_bob["maxima_per_footstep"] == pytest.approx(2.0, abs=0.2)


def test_band_coverage_and_the_stride_angles_of_a_known_curve():
    x = np.linspace(0.0, 100.0, 51)
    assert band_coverage(x, x, np.ones(51)) == 1.0
    assert band_coverage(x + 3.0, x, np.ones(51)) == 0.0
    assert band_coverage(x + 3.0, x, np.ones(51), k=2.0, min_half_width=10.0) == 1.0
    t, q, grf = _walk(stance=0.62, stride_time=1.0, n_strides=6)
    q[:, 3:] = np.sin(2 * np.pi * t)[:, None] * np.arange(1, 7)  # every joint 1-periodic in the stride
    st = [s for s in strides(t, grf, W) if s.foot == 0]
    ang = stride_angles(t, q[:, 3:], st, x)
    landing = t[st[0].on]
    expect = np.sin(2 * np.pi * (landing + x / 100.0))
    np.testing.assert_allclose(ang[0, :, 0], expect, atol=2e-3)
    np.testing.assert_allclose(ang[0, :, 2], 3 * expect, atol=6e-3)


def test_code_formulas_at_the_values_data_md_quotes():
    assert kerr_dlf1(1.8) == pytest.approx(0.33, abs=0.005)
    assert kerr_dlf1(2.0) == pytest.approx(0.40, abs=0.01)
    d = young_dlf(1.8)
    assert d[0] == pytest.approx(0.41 * 0.85) and d[3] == pytest.approx(0.013 + 0.0065 * 7.2)
    assert young_dlf(3.0)[0] == 0.56


def test_bad_input_is_refused():
    t, q, grf = _walk(n_strides=2)
    with pytest.raises(ValueError, match="heel strikes"):
        gait_load(t, q, grf, W)
    with pytest.raises(ValueError, match="strikes_per_footstep"):
        gait_load(*_walk(), W, strikes_per_footstep=3)
    with pytest.raises(ValueError, match="skip_footsteps"):
        gait_load(*_walk(), W, skip_footsteps=-1)


def test_normative_data_are_the_sources_and_in_project_signs():
    n = load_normative()
    assert n.cycle_percent[0] == 0.0 and n.cycle_percent[-1] == 100.0 and n.cycle_percent.size == 51
    hip, knee, ankle = n.angle_mean.T
    # Fukuchi 2018 (README of the data): hip +31.1 at heel strike, -8.6 near 54 %; knee swing
    # peak 63.0 deg flexion at 74 % (negative here: extension +); ankle -11.6 near 65 %
    assert hip[0] == pytest.approx(31.1, abs=0.05)
    assert hip.min() == pytest.approx(-8.6, abs=0.2) and 50 <= n.cycle_percent[np.argmin(hip)] <= 56
    assert knee.min() == pytest.approx(-63.0, abs=0.2) and 72 <= n.cycle_percent[np.argmin(knee)] <= 76
    assert ankle.min() == pytest.approx(-11.6, abs=0.3) and 62 <= n.cycle_percent[np.argmin(ankle)] <= 66
    assert np.all(n.angle_sd > 0)
    # Gutenberg 2021: 1.154 BW at 22 % stance, trough 0.711 at 49 %, 1.178 at 78 %
    shape = force_shape(n.force_mean)
    assert (shape["peak1"], shape["peak1_at"]) == pytest.approx((1.154, 22.0), abs=1e-3)
    assert (shape["trough"], shape["trough_at"]) == pytest.approx((0.711, 49.0), abs=1e-3)
    assert (shape["peak2"], shape["peak2_at"]) == pytest.approx((1.178, 78.0), abs=1e-3)
    assert shape["n_maxima"] == 2
    # one foot's mean force x stance x 2 feet = 1 BW (level walking)
    assert 2 * n.force_mean.mean() * n.timing["stance_fraction"]["mean"] == pytest.approx(1.0, abs=0.02)
    assert math.isclose(n.timing["double_support_total_fraction"]["mean"],
                        2 * (n.timing["stance_fraction"]["mean"] - 0.5), abs_tol=0.01)


def _points_record(stance=0.62, stride_time=1.1, n_strides=2, bob=0.04, dt=1e-3):
    """The synthetic walk at 1-ms steps in the inverse-dynamics format: t (n + 1,), q (n + 1, 9),
    force per contact point (n, 4, 2) with each foot's force split between heel and toe."""
    t = np.arange(0.0, n_strides * stride_time + dt / 2, dt)
    shape = lambda u: np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2)  # noqa: E731
    g = np.zeros((t.size - 1, 4, 2))
    for f in (0, 1):
        phase = ((t[:-1] - (0.5 - 0.5 * f) * stride_time) % stride_time) / stride_time
        on = phase < stance
        force = np.where(on, shape(np.where(on, phase / stance, 0.0)) * W, 0.0)
        g[:, 2 * f, 1] = g[:, 2 * f + 1, 1] = 0.5 * force
    q = np.zeros((t.size, 9))
    q[:, 1] = 1.0 + 0.5 * bob * np.sin(2 * np.pi * t / (0.5 * stride_time))
    return t, q, g


def test_plan_load_measures_of_a_known_walk():
    from bridgewalk_env.gait.load import plan_load_measures

    t, q, g = _points_record(stance=0.62, bob=0.04)
    m = plan_load_measures(t, q, g, W, 0.55, 4)
    # loaded = above 5 % BW: the shape is below it for a sliver u < u0 and u > 1 - u0
    u = np.linspace(0.0, 1.0, 200001)
    loaded = np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2) > 0.05
    length = 0.62 * loaded.mean()  # each foot's loaded share of the stride
    # 10-ms means: each loading and unloading is placed to within one 10-ms sample (0.009 of the stride)
    assert m["stance_fraction"] == pytest.approx(length, abs=0.02)
    assert m["double_support"] == pytest.approx(2 * (length - 0.5), abs=0.04)
    assert m["extra_maxima"] == 0.0
    assert m["bob_deviation"] == pytest.approx(0.0, abs=1e-4)
    assert m["extra_bumps"] == 0.0
    # DLF2-4 of this total force against an FFT over the 4 whole footsteps (10-ms means)
    tot = g[:2200].reshape(-1, 10, 4, 2)[:, :, :, 1].sum(axis=2).mean(axis=1)
    spec = 2 * np.abs(np.fft.rfft(tot)) / tot.size / W
    expect = sum(max(0.0, spec[4 * i] - 0.07) for i in (2, 3, 4))
    assert m["dlf_excess"] == pytest.approx(expect, abs=2e-3)
    m2 = plan_load_measures(*_points_record(stance=0.62, bob=0.02), W, 0.55, 4)
    assert m2["bob_deviation"] == pytest.approx(0.01, abs=1e-4)


def test_plan_load_measures_of_a_footstep_of_no_whole_number_of_samples():
    """A pedestrian's footstep (here 0.6125 s on 10-ms samples) judged over a record cut to
    whole samples: the measures are those of the same walk at a whole-sample footstep."""
    from bridgewalk_env.gait.load import plan_load_measures

    T = 0.6125
    t, q, g = _points_record(stance=0.62, stride_time=2 * T, n_strides=3, bob=0.04, dt=1e-2)
    k = int(3 * T / 1e-2)  # three footsteps, rounded down: the record is one sample short of 3 T
    m = plan_load_measures(t[:k + 1], q[:k + 1], g[:k], W, T, 3)
    ref = plan_load_measures(*_points_record(stance=0.62, stride_time=1.2, n_strides=3, bob=0.04, dt=1e-2), W, 0.6, 3)
    assert m["stance_fraction"] == pytest.approx(ref["stance_fraction"], abs=0.02)
    assert m["bob_deviation"] == pytest.approx(0.0, abs=1e-4) and m["extra_bumps"] == 0.0


def _rolling_record(share):
    """The synthetic walk with each foot's force split heel / toe as 1 − share(u) / share(u)
    over its stance (u in [0, 1]); heel at x = 0 and toe at x = 0.2 m, still."""
    t, q, g = _points_record(stance=0.62, n_strides=2)
    stride_time, stance = 1.1, 0.62
    for f in (0, 1):
        phase = ((t[:-1] - (0.5 - 0.5 * f) * stride_time) % stride_time) / stride_time
        u = np.clip(phase / stance, 0.0, 1.0)
        force = g[:, 2 * f, 1] + g[:, 2 * f + 1, 1]
        g[:, 2 * f, 1], g[:, 2 * f + 1, 1] = (1.0 - share(u)) * force, share(u) * force
    pos = np.zeros((t.size, 4, 2))
    pos[:, 1::2, 0] = 0.2
    return t, pos, g


def test_cop_backward_travel_of_a_rolling_and_of_a_rocking_foot():
    from bridgewalk_env.gait.load import cop_backward_travel

    # heel to toe once per stance: no backward travel
    t, pos, g = _rolling_record(lambda u: u)
    assert cop_backward_travel(t, pos, g, W, 0.55, 4) < 1e-6
    # heel -> toe -> heel -> toe (share 0 -> 1 -> 0 -> 1 at u = 1/3, 2/3): each stance's centre
    # of pressure goes back by the whole foot (0.2 m) once, for u in [1/3, 2/3]. Over the 2
    # strides from t = 0 four stances hold that reversal whole (the right foot's first stance
    # is past it at t = 0, its last one is cut at u = 0.81): 4 x 0.2 m / 4 footsteps.
    # 10-ms means miss the turning points by at most (3 pi du)^2 / 4 of the foot, du = 0.0073
    t, pos, g = _rolling_record(lambda u: 0.5 * (1.0 - np.cos(3.0 * np.pi * u)))
    assert cop_backward_travel(t, pos, g, W, 0.55, 4) == pytest.approx(0.2, abs=2e-3)
    # the measure follows the feet: moving the whole record 1 m forward changes nothing
    pos[:, :, 0] += 1.0
    assert cop_backward_travel(t, pos, g, W, 0.55, 4) == pytest.approx(0.2, abs=2e-3)
    # a foot that hops off its toe for 50 ms (shorter than a swing) in mid-stance and lands
    # back on its heel still rolls backwards by the whole foot; a real swing is not counted
    t, pos, g = _rolling_record(lambda u: np.where(u < 0.5, 2.0 * u, 2.0 * u - 1.0))
    phase = ((t[:-1] - 0.5 * 1.1) % 1.1) / 1.1 / 0.62  # the right foot's u
    g[np.abs(phase - 0.5) < 0.025 / (0.62 * 1.1), :2, 1] = 0.0
    hop = cop_backward_travel(t, pos, g, W, 0.55, 4)
    # each foot holds the mid-stance jump toe -> heel (0.2 m) in 2 of its stances; the right
    # foot's is cut to the loaded ends of the gap, u = 0.5 ± du (du = 25 ms of its 0.682-s
    # stance): 0.2 (1 − 4 du). Without the gap rule that foot would count nothing (0.1).
    # 10-ms means place each end to within one sample (0.0147 of the stance: ±0.006 m a jump)
    du = 0.025 / (0.62 * 1.1)
    assert hop == pytest.approx((2 * 0.2 * (1 - 4 * du) + 2 * 0.2) / 4, abs=0.01)


def test_the_load_terms_of_j_are_off_by_default_and_wired_to_their_measures():
    from bridgewalk_env.gait.inverse_dynamics import (LOAD_TERMS, CostWeights, footstep_cost, normative_angle_excess,
                                                      simulate_plan)
    from bridgewalk_env.gait.library import load_gait
    from bridgewalk_env.dynamics import integrator as K
    from bridgewalk_env.gait.kernels import contact_trajectory
    from bridgewalk_env.gait.load import cop_backward_travel, plan_load_measures
    from bridgewalk_env.human import HumanBody

    body, plan = HumanBody.default(), load_gait("normal")
    j0, t0 = footstep_cost(plan, body, details=True)
    assert all(t0[k] == 0.0 for k in LOAD_TERMS)
    w = CostWeights(stance=2.0, double_support=3.0, ripple=0.5, dlf=4.0, bob=50.0, bob_bumps=1.5, grf_shape=2.5,
                    grf_ap=1.5, angles=0.7, rolling=3.0)
    j1, t1 = footstep_cost(plan, body, w, details=True)
    sim = simulate_plan(plan, body, 2.0)
    nm = load_normative()
    m = plan_load_measures(sim["t"], sim["q"], sim["grf"], body.weight, plan.step_time, 2,
                           reference=(nm.stance_percent, nm.force_mean), reference_ap=(nm.fx_stance_percent, nm.fx_mean))
    timing = nm.timing
    assert t1["grf_shape"] == pytest.approx((2.5 * m["force_deviation"]) ** 2)
    assert t1["grf_ap"] == pytest.approx((1.5 * m["ap_deviation"]) ** 2) and t1["grf_ap"] > 0
    assert t1["angles"] == pytest.approx((0.7 * normative_angle_excess(plan)) ** 2)
    assert t1["grf_shape"] > 0 and t1["angles"] > 0
    assert t1["stance"] == pytest.approx((2.0 * (m["stance_fraction"] - timing["stance_fraction"]["mean"])) ** 2)
    assert t1["ripple"] == pytest.approx((0.5 * m["extra_maxima"]) ** 2)
    assert t1["dlf"] == pytest.approx((4.0 * m["dlf_excess"]) ** 2)
    pos, vel = np.empty((len(sim["q"]), 4, 2)), np.empty((len(sim["q"]), 4, 2))
    contact_trajectory(sim["q"], sim["qd"], body.tree, K.new_workspace(), pos, vel)
    travel = cop_backward_travel(sim["t"], pos, sim["grf"], body.weight, plan.step_time, 2)
    assert t1["rolling"] == pytest.approx((3.0 * travel) ** 2) and travel > 0.0
    assert j1 == pytest.approx(j0 + sum(t1[k] for k in LOAD_TERMS))
    assert j1 > j0  # today's plan hops: it pays for it


def test_force_deviation_is_the_rms_against_a_reference_profile():
    from bridgewalk_env.gait.load import plan_load_measures

    t, q, g = _points_record(stance=0.62, n_strides=3)
    shape = lambda u: np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2)  # noqa: E731
    pct = np.linspace(0.0, 100.0, 51)
    assert np.isnan(plan_load_measures(t, q, g, W, 0.55, 6)["force_deviation"])
    # the walk's own shape: the measured stance is the part above 5 % BW, u in [u0, 1 - u0],
    # stretched over 0-100 %; the expected RMS is that of the stretch (10-ms samples: ±0.01)
    u0 = optimize.brentq(lambda u: shape(u) - 0.05, 0.0, 0.2)
    stretched = shape(u0 + (1.0 - 2.0 * u0) * pct / 100.0)
    same = plan_load_measures(t, q, g, W, 0.55, 6, reference=(pct, shape(pct / 100.0)))
    expect = np.sqrt(np.mean((stretched - shape(pct / 100.0)) ** 2))
    assert same["force_deviation"] == pytest.approx(expect, abs=0.01)
    exact = plan_load_measures(t, q, g, W, 0.55, 6, reference=(pct, stretched))
    assert exact["force_deviation"] < 0.01
    # a reference 0.2 BW higher everywhere: RMS 0.2 BW
    up = plan_load_measures(t, q, g, W, 0.55, 6, reference=(pct, stretched + 0.2))
    assert up["force_deviation"] == pytest.approx(0.2, abs=0.01)
    # no complete stance inside the window: a whole body weight
    flat = np.zeros_like(g)
    flat[:, :, 1] = 0.25 * W
    assert plan_load_measures(t, q, flat, W, 0.55, 6, reference=(pct, shape(pct / 100.0)))["force_deviation"] == 1.0


def test_ap_deviation_is_the_rms_of_the_horizontal_force_against_a_reference():
    """The horizontal counterpart of ``force_deviation``: a walk whose feet push forward with
    0.2 of their vertical force matches 0.2 × its own stretched shape, and against a zero
    reference deviates by that profile's RMS; a foot pushing 0.1 BW harder everywhere is
    0.1 BW off; without ``reference_ap`` NaN (the vertical measure unchanged)."""
    from bridgewalk_env.gait.load import plan_load_measures

    t, q, g = _points_record(stance=0.62, n_strides=3)
    g[:, :, 0] = 0.2 * g[:, :, 1]
    shape = lambda u: np.sin(np.pi * u) * (0.75 + 0.45 * np.sin(2 * np.pi * u) ** 2)  # noqa: E731
    pct = np.linspace(0.0, 100.0, 51)
    u0 = optimize.brentq(lambda u: shape(u) - 0.05, 0.0, 0.2)
    stretched = 0.2 * shape(u0 + (1.0 - 2.0 * u0) * pct / 100.0)
    m = plan_load_measures(t, q, g, W, 0.55, 6)
    assert np.isnan(m["ap_deviation"])
    assert plan_load_measures(t, q, g, W, 0.55, 6, reference_ap=(pct, stretched))["ap_deviation"] < 0.01
    zero = plan_load_measures(t, q, g, W, 0.55, 6, reference_ap=(pct, np.zeros_like(pct)))["ap_deviation"]
    assert zero == pytest.approx(np.sqrt(np.mean(stretched**2)), abs=0.005)
    assert plan_load_measures(t, q, g, W, 0.55, 6, reference_ap=(pct, stretched - 0.1))["ap_deviation"] == \
        pytest.approx(0.1, abs=0.01)


def test_normative_angle_excess_is_zero_inside_one_sd_and_counts_sds_outside():
    from bridgewalk_env.gait.inverse_dynamics import normative_angle_excess
    from bridgewalk_env.gait.spline import GaitPlan
    from bridgewalk_env.gait.template import fit_supporting_points

    n = load_normative()
    tau = n.cycle_percent[:-1] / 100.0

    def plan(shift_sd, touchdown=0.0):
        psi = np.radians(n.angle_mean + shift_sd * n.angle_sd)[:-1]
        pts = fit_supporting_points((tau + touchdown) % 1.0, psi, 25, 1.1)
        return GaitPlan("x", 0.55, np.arange(25) / 25, pts, np.zeros(5), 0.55, (touchdown,))

    assert normative_angle_excess(plan(0.0)) < 0.05  # the mean itself (spline fit error only)
    assert normative_angle_excess(plan(0.0, touchdown=0.3)) < 0.05  # 0 % follows the touchdown
    assert normative_angle_excess(plan(3.0)) == pytest.approx(2.0, abs=0.1)  # 3 SD out: 2 beyond the band


def test_person_deficits_are_zero_inside_the_bands_and_grow_outside():
    from bridgewalk_env.gait.load import PERSON_BANDS, person_deficits, person_measures

    raw = lambda u: np.sin(np.pi * u) ** 0.6 * (0.8 + 0.45 * np.sin(2 * np.pi * u) ** 2)  # noqa: E731
    scale = 1.0 / (2 * 0.61 * raw(np.linspace(0.0, 1.0, 100001)).mean())  # two feet carry one body weight
    m_shape = lambda u: scale * raw(u)  # noqa: E731
    person = gait_load(*_walk(stance=0.61, bob=0.04, shape=m_shape), W, skip_footsteps=2)
    d = person_deficits(person)
    m = person_measures(person)
    for name in ("stance_fraction", "double_support_initial", "double_support_terminal", "mean_bw", "bob",
                 "bob_maxima", "n_maxima"):
        assert d[name] == 0.0, (name, m[name])
    hop = gait_load(*_walk(stance=0.50, bob=0.02, shape=m_shape), W, skip_footsteps=2)
    dh, mh = person_deficits(hop), person_measures(hop)
    lo, hi = PERSON_BANDS["stance_fraction"]
    assert dh["stance_fraction"] == pytest.approx((lo - mh["stance_fraction"]) / (hi - lo))
    assert dh["double_support_initial"] == pytest.approx(PERSON_BANDS["double_support"][0] / 0.06)  # none at all
    assert dh["bob"] == pytest.approx((0.03 - mh["bob"]) / 0.02)

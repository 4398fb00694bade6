"""The fore-aft (anterior-posterior) ground reaction band of one foot
(``grf_ap.csv``: Fukuchi 2018 treadmill T05, put on % stance) against its source's values,
the impulse balance of level walking and the project's sign (+ forward, braking first)."""

from dataclasses import fields

import numpy as np
import pytest

from bridgewalk_env.gait.normative import NORMATIVE_DIR, NormativeGait, load_normative

G = 9.80665  # the csv is the source's N/kg / G
TOE_OFF = 61.77  # % of the cycle (README): source cycle % = stance % * TOE_OFF / 100


def test_the_band_is_loaded_read_only_after_the_existing_fields():
    n = load_normative()
    assert load_normative() is n  # cached
    names = [f.name for f in fields(NormativeGait)]
    assert names[:7] == ["cycle_percent", "angle_mean", "angle_sd", "stance_percent", "force_mean", "force_sd",
                         "timing"]
    assert names[7:] == ["fx_stance_percent", "fx_mean", "fx_sd"]
    assert n.fx_stance_percent.tolist() == list(range(101))
    assert n.fx_mean.shape == n.fx_sd.shape == (101,) and (n.fx_sd >= 0).all()
    for a in (n.fx_stance_percent, n.fx_mean, n.fx_sd):
        with pytest.raises(ValueError):
            a[0] = 1.0
    assert (NORMATIVE_DIR / "grf_ap.csv").read_text().splitlines()[0] == "percent_stance,fx_mean_bw,fx_sd_bw"


def test_the_sources_peaks_and_zero_crossing():
    """Source (N/kg over % cycle): braking −1.5892 at 11 %, propulsion +1.8362 at 54 %, zero
    crossing between 34 % (−0.0152) and 35 % (+0.0378)."""
    n = load_normative()
    s, fx = n.fx_stance_percent, n.fx_mean
    ib, ip = int(np.argmin(fx)), int(np.argmax(fx))
    # peaks to 0.001 BW: the 1 % stance grid falls between the source's 1 % cycle points
    assert fx[ib] == pytest.approx(-1.5892 / G, abs=1e-3)  # −0.161 BW
    assert abs(s[ib] - 11 / TOE_OFF * 100) <= 1.0  # 17.8 % stance
    assert fx[ip] == pytest.approx(1.8362 / G, abs=1e-3)  # +0.187 BW
    assert abs(s[ip] - 54 / TOE_OFF * 100) <= 1.0  # 87.4 % stance
    k = int(np.nonzero((fx[10:-1] < 0) & (fx[11:] >= 0))[0][0]) + 10
    zc = s[k] - fx[k] * (s[k + 1] - s[k]) / (fx[k + 1] - fx[k])
    assert zc == pytest.approx((34 + 0.0152 / (0.0152 + 0.0378)) / TOE_OFF * 100, abs=0.3)  # 55.5 %
    # between-curve SD at the peaks: source 0.4039, 0.3859 N/kg at 10, 11 % and 0.2822 N/kg at 54 %
    assert n.fx_sd[ib] == pytest.approx(0.0403, abs=0.002) and n.fx_sd[ip] == pytest.approx(0.2822 / G, abs=0.002)


def test_the_band_agrees_with_the_printed_literature_ranges():
    """Braking −0.15…−0.2 BW near 15–20 % stance, propulsion ≈ +0.2 BW; its propulsive peak and
    zero crossing are a little late for this treadmill set (87 %, 55 %: README caveats)."""
    n = load_normative()
    ib, ip = int(np.argmin(n.fx_mean)), int(np.argmax(n.fx_mean))
    assert -0.20 <= n.fx_mean[ib] <= -0.15 and 15 <= n.fx_stance_percent[ib] <= 20
    assert 0.15 <= n.fx_mean[ip] <= 0.25 and 80 <= n.fx_stance_percent[ip] <= 90


def test_braking_first_then_propulsion():
    n = load_normative()
    s, fx = n.fx_stance_percent, n.fx_mean
    assert (fx[(s >= 5) & (s <= 45)] < 0).all()  # the ground holds the foot back after heel strike
    assert (fx[(s >= 60) & (s <= 95)] > 0).all()  # and pushes it forward before toe-off
    assert abs(fx[0]) < 0.01 and abs(fx[-1]) < 0.02  # small at both ends of stance


def test_level_walking_impulse_balance():
    """At a steady speed the foot's fore-aft impulse is zero: the source's mean AP force over the
    stride is +0.0101 N/kg (+0.001 BW), 4 % of its braking impulse; the stance curve keeps that."""
    n = load_normative()
    s, fx = n.fx_stance_percent, n.fx_mean
    braking = np.trapezoid(np.minimum(fx, 0.0), s) / 100.0
    propulsion = np.trapezoid(np.maximum(fx, 0.0), s) / 100.0
    mean = np.trapezoid(fx, s) / 100.0
    assert braking == pytest.approx(-0.0408, abs=0.001) and propulsion == pytest.approx(0.0423, abs=0.001)
    assert abs(mean) < 0.002  # BW over stance
    assert abs(mean) / abs(braking) < 0.06

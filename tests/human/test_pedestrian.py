"""Pedestrians and dynamic similarity at the body level: ranges, scaled anthropometry, scaled contact."""


import pytest

from bridgewalk_env.human import HumanBody, HumanConfig
from bridgewalk_env.human.pedestrian import HEIGHT_RANGE, MASS_RANGE, PACE_RANGE, Pedestrian
from bridgewalk_env.human.similarity import Similarity


@pytest.mark.parametrize("key, bad, allowed", [
    ("mass", 44.9, MASS_RANGE), ("mass", 120.1, MASS_RANGE), ("height", 1.49, HEIGHT_RANGE),
    ("height", 2.01, HEIGHT_RANGE), ("pace", 1.4, PACE_RANGE), ("pace", 2.5, PACE_RANGE)])
def test_out_of_range_values_are_refused_naming_parameter_and_range(key, bad, allowed):
    with pytest.raises(ValueError, match=rf"pedestrian\.{key}.*\[{allowed[0]}, {allowed[1]}\]"):
        Pedestrian(**{key: bad})


@pytest.mark.parametrize("value", [float("nan"), float("inf"), "heavy"])
def test_non_finite_or_non_numeric_values_are_refused(value):
    with pytest.raises(ValueError, match="pedestrian.mass"):
        Pedestrian(mass=value)


def test_unknown_keys_and_non_mappings_are_refused():
    with pytest.raises(ValueError, match="unknown pedestrian key.*weight.*valid keys: height, mass, pace"):
        Pedestrian.from_mapping({"weight": 80})
    with pytest.raises(ValueError, match="must be a mapping"):
        Pedestrian.from_mapping([75, 1.8])
    assert Pedestrian.from_mapping({"height": 1.7}) == Pedestrian(75.0, 1.7, None)


def test_the_reference_pedestrian_is_the_shipped_body():
    ref = HumanConfig.from_yaml()
    assert Pedestrian().config() == ref
    assert Pedestrian().similarity().identity


def test_a_pedestrians_body_is_winters_table_at_its_mass_and_height():
    ref = HumanBody.default()
    ped = Pedestrian(mass=96.0, height=1.62)
    body = ped.body()
    mu, lam = 96.0 / 75.0, 1.62 / 1.80
    assert body.config.body_mass == pytest.approx(96.0) and body.config.height == pytest.approx(1.62)
    assert body.weight == pytest.approx(96.0 * 9.81)
    for seg in ("torso", "thigh", "shank", "foot"):  # m ∝ μ, L ∝ λ, I ∝ μλ²
        assert body.config.mass(seg) == pytest.approx(mu * ref.config.mass(seg), rel=1e-12)
        assert body.config.length(seg) == pytest.approx(lam * ref.config.length(seg), rel=1e-12)
        assert body.config.inertia(seg) == pytest.approx(mu * lam ** 2 * ref.config.inertia(seg), rel=1e-12)
    assert body.config.leg_length == pytest.approx(lam * ref.config.leg_length, rel=1e-12)
    # the heel pad compresses by the same fraction of the height under the same share of weight
    k, k_ref = body.config.contact.stiffness, ref.config.contact.stiffness
    assert (body.weight / k) / 1.62 == pytest.approx((ref.weight / k_ref) / 1.80, rel=1e-12)


def test_similarity_scales_follow_their_dimensions():
    s = Similarity(mass_ratio=1.3, length_ratio=1.21)
    assert s.time == pytest.approx(1.1) and s.velocity == pytest.approx(1.1) and s.rate == pytest.approx(1 / 1.1)
    assert s.force == 1.3 and s.torque == pytest.approx(1.3 * 1.21)
    assert s.rotational_damping == pytest.approx(1.3 * 1.21 * 1.1)
    assert s.stiffness == pytest.approx(1.3 / 1.21) and s.damping == pytest.approx(1.3 / 1.1)
    c = s.contact(HumanConfig.from_yaml().contact)
    ref = HumanConfig.from_yaml().contact
    # Hunt–Crossley: c_hc · v is dimensionless; the slip velocity is a velocity
    assert c.hunt_crossley * c.slip_velocity == pytest.approx(ref.hunt_crossley * ref.slip_velocity)
    assert c.friction == ref.friction
    with pytest.raises(ValueError, match="length_ratio"):
        Similarity(1.0, 0.0)

"""The pedestrian population: its distributions, truncation, and refusals."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.stats import lognorm, truncnorm

from bridgewalk_env.human.pedestrian import HEIGHT_RANGE, MASS_RANGE, PACE_RANGE
from bridgewalk_env.human.population import Population


def test_draws_follow_the_populations_distributions():
    rng = np.random.default_rng(1)
    peds = [Population().draw(rng) for _ in range(4000)]
    m = np.array([p.mass for p in peds])
    h = np.array([p.height for p in peds])
    f = np.array([p.pace for p in peds])
    assert m.min() >= MASS_RANGE[0] and m.max() <= MASS_RANGE[1]
    assert h.min() >= HEIGHT_RANGE[0] and h.max() <= HEIGHT_RANGE[1]
    assert f.min() >= PACE_RANGE[0] and f.max() <= PACE_RANGE[1]
    # lognormal with mean 75 and SD 15 kg, truncated to [45, 120]: its moments by quadrature
    s2 = math.log(1 + (15 / 75) ** 2)
    dist = lognorm(math.sqrt(s2), scale=75 * math.exp(-0.5 * s2))
    z = dist.cdf(120) - dist.cdf(45)
    mean = quad(lambda x: x * dist.pdf(x), 45, 120)[0] / z
    sd = math.sqrt(quad(lambda x: (x - mean) ** 2 * dist.pdf(x), 45, 120)[0] / z)
    assert m.mean() == pytest.approx(mean, abs=3 * sd / math.sqrt(m.size))
    assert m.std() == pytest.approx(sd, rel=0.05)
    for x, (mu, sigma, (lo, hi)) in ((h, (1.75, 0.10, HEIGHT_RANGE)), (f, (1.87, 0.19, PACE_RANGE))):
        d = truncnorm((lo - mu) / sigma, (hi - mu) / sigma, loc=mu, scale=sigma)
        assert x.mean() == pytest.approx(d.mean(), abs=3 * d.std() / math.sqrt(x.size))
        assert x.std() == pytest.approx(d.std(), rel=0.05)


def test_the_pace_is_drawn_inside_what_the_family_walks_at_the_drawn_height():
    rng = np.random.default_rng(2)
    band = lambda height: (1.9 * math.sqrt(1.8 / height), 1.95 * math.sqrt(1.8 / height))  # noqa: E731
    for _ in range(200):
        p = Population().draw(rng, band)
        lo, hi = band(p.height)
        assert lo <= p.pace <= min(hi, PACE_RANGE[1])
    with pytest.raises(ValueError, match="no pace walkable"):
        Population().draw(rng, lambda h: (2.5, 2.6))


def test_draws_are_seeded_and_bad_parameters_refused():
    a = [Population().draw(np.random.default_rng(5)) for _ in range(2)]
    assert a[0] == a[1]
    with pytest.raises(ValueError, match="population.mass_sd"):
        Population(mass_sd=0.0)

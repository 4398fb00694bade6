import numpy as np
import pytest

from bridgewalk_env.human import HumanBody


@pytest.fixture(scope="session")
def body() -> HumanBody:
    return HumanBody.default()


@pytest.fixture(scope="session")
def paper_body() -> HumanBody:
    """The default body on the paper's linear contact law (k = 1e5 N/m, b = 3000 N s/m per
    point, no Hunt-Crossley term; docs/model.md): the shipped body stands on heel pads, on
    which a body held rigid by joint PD alone does not stay upright (it rocks off its pads
    within 2 s), so the standing checks of the integrator and the coupling use this one."""
    import dataclasses

    b = HumanBody.default()
    contact = dataclasses.replace(b.config.contact, stiffness=1.0e5, damping=3000.0, hunt_crossley=0.0)
    return HumanBody(dataclasses.replace(b.config, contact=contact))


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261212)


@pytest.fixture
def random_state(rng):
    """random_state(scale=0.6) -> a random (q, qd): angles within ±scale rad, rates of order 1."""

    def draw(scale: float = 0.6) -> tuple[np.ndarray, np.ndarray]:
        q = np.concatenate([[rng.uniform(-1, 1), rng.uniform(0.8, 1.2)], rng.uniform(-scale, scale, 7)])
        return q, rng.normal(size=9)

    return draw

"""Observation and action options: force_units, observation (flat | dict), residual (true | false);
validated up front, the same in the single env, the native vector env and the SB3 VecEnv."""

import gymnasium as gym
import numpy as np
import pytest

import bridgewalk_env.envs.bridgewalk as single_module
from bridgewalk_env.config import ConfigError
from bridgewalk_env.control.baseline import load_baseline_gains
from bridgewalk_env.envs.bridgewalk import BridgeWalkEnv
from bridgewalk_env.envs.config import load_env_config
from bridgewalk_env.envs.vector import BridgeWalkVectorEnv
from bridgewalk_env.human import HumanBody

ACTIONS = np.random.default_rng(7).uniform(-0.5, 0.5, size=(12, 6))


def _run(env, seed=4, actions=ACTIONS, compliance=20.0):
    """Observations of a reset and len(actions) steps (stops at the episode's end)."""
    obs = [env.reset(seed=seed, options={"compliance": compliance})[0]]
    rewards = []
    for a in actions:
        o, r, terminated, truncated, _ = env.step(a)
        obs.append(o)
        rewards.append(r)
        if terminated:
            break
    return obs, rewards


@pytest.mark.parametrize("key, value, allowed", [
    ("force_units", "kN", "newton, body_weight"),
    ("observation", "tuple", "flat, dict"),
    ("residual", "no", "true or false"),
    ("residual", 1, "true or false"),
])
def test_bad_option_is_refused_naming_the_key_and_the_values(key, value, allowed):
    with pytest.raises(ConfigError, match=f"{key}.*{allowed}"):
        load_env_config(**{key: value})


def test_bad_option_is_refused_before_any_work(monkeypatch):
    def no_work(*args, **kwargs):
        raise AssertionError("the walkers were built before the config was checked")

    monkeypatch.setattr(single_module, "WalkerBatch", no_work)
    with pytest.raises(ConfigError, match="force_units"):
        BridgeWalkEnv(force_units="newtons")
    with pytest.raises(ConfigError, match="observation"):
        gym.make("BridgeWalk-v0", observation="Dict")


def test_defaults_are_newton_flat_residual():
    cfg = load_env_config()
    assert (cfg.force_units, cfg.observation, cfg.residual) == ("newton", "flat", True)


def test_forces_in_body_weights_are_the_newtons_over_m_g():
    weight = HumanBody.default().total_mass * 9.81  # 75 kg walker, g = 9.81 m/s^2
    newton, bw = BridgeWalkEnv(), BridgeWalkEnv(force_units="body_weight")
    assert newton.observation_units[31] == "N" and bw.observation_units[31] == "body weight"
    assert bw.observation_units[:31] == newton.observation_units[:31]
    on, _ = _run(newton)
    ob, _ = _run(bw)
    assert len(on) == len(ob)
    forces = slice(31, 39)
    loaded = 0
    for a, b in zip(on, ob):
        np.testing.assert_array_equal(a[:31], b[:31])  # everything else bit for bit
        np.testing.assert_allclose(b[forces], a[forces] / weight, rtol=1e-6, atol=1e-9)
        loaded += a[32] + a[34] + a[36] + a[38] > 0.5 * weight
    assert loaded >= 3  # the comparison saw the walker standing on its feet
    # and the loads are O(1): the vertical forces sum to about one body weight in stance
    assert 0.3 < max(b[32] + b[34] + b[36] + b[38] for b in ob) < 3.0


@pytest.mark.parametrize("privileged", [False, True])
def test_dict_blocks_concatenate_to_the_flat_vector_in_the_documented_order(privileged):
    flat = BridgeWalkEnv(privileged=privileged, force_units="body_weight")
    named = BridgeWalkEnv(privileged=privileged, force_units="body_weight", observation="dict")
    space = named.observation_space
    assert isinstance(space, gym.spaces.Dict)
    assert list(space.keys()) == list(flat.observation_structure) == list(named.observation_structure)
    assert ("bridge" in space.keys()) == privileged
    for name, size in flat.observation_structure.items():
        assert space[name].shape == (size,) and space[name].dtype == np.float32
    assert np.array_equal(np.concatenate([space[k].low for k in space.keys()]), flat.observation_space.low)
    of, _ = _run(flat)
    od, _ = _run(named)
    for a, b in zip(of, od):
        assert space.contains(b)
        np.testing.assert_array_equal(np.concatenate([b[k] for k in flat.observation_structure]), a)
        np.testing.assert_array_equal(gym.spaces.flatten(space, b), a)  # FlattenObservation gives it back


def test_full_torque_mode_zero_action_commands_zero_joint_torque():
    env = BridgeWalkEnv(residual=False)
    limit = load_baseline_gains("normal").torque_limit.per_joint()
    np.testing.assert_array_equal(env.residual_limit, limit)  # the action is scaled to the torque limits
    env.reset(seed=0, options={"compliance": 1.0})
    steps = 0
    for _ in range(20):
        *_, terminated, _, _ = env.step(np.zeros(6))
        np.testing.assert_array_equal(env.batch.u[0], 0.0)  # mean joint torque over the step
        steps += 1
        if terminated:
            break
    assert steps >= 5
    env.reset(seed=0, options={"compliance": 1.0})
    a = np.array([0.1, -0.2, 0.3, -0.05, 0.4, -1.0])
    env.step(a)
    np.testing.assert_allclose(env.batch.u[0], a * limit, rtol=1e-12, atol=1e-12)  # no baseline torque added


def test_residual_mode_is_unchanged_and_adds_the_baseline():
    default, explicit = BridgeWalkEnv(), BridgeWalkEnv(residual=True, force_units="newton", observation="flat")
    oa, ra = _run(default)
    ob, rb = _run(explicit)
    for a, b in zip(oa, ob):
        np.testing.assert_array_equal(a, b)
    assert ra == rb
    default.reset(seed=0, options={"compliance": 1.0})
    default.step(np.zeros(6))
    assert np.abs(default.batch.u[0]).max() > 1.0  # zero residual: the baseline's torque, N m
    np.testing.assert_allclose(default.residual_limit, 0.3 * load_baseline_gains("normal").torque_limit.per_joint())


@pytest.mark.parametrize("options", [
    {"force_units": "body_weight", "observation": "dict"},
    {"force_units": "body_weight", "residual": False, "privileged": True},
])
def test_vector_env_honours_the_options_step_for_step(options):
    n = 2
    vec = BridgeWalkVectorEnv(n, **options)
    singles = [BridgeWalkEnv(**options) for _ in range(n)]
    assert vec.single_observation_space == singles[0].observation_space
    obs, _ = vec.reset(seed=3, options={"compliance": 30.0})
    ref = [e.reset(seed=3 + i, options={"compliance": 30.0})[0] for i, e in enumerate(singles)]
    for k in range(8):
        for i in range(n):
            got, want = vec.observation_format.row(obs, i), ref[i]
            if isinstance(want, dict):
                assert list(got) == list(want)
                for key in want:
                    np.testing.assert_array_equal(got[key], want[key])
            else:
                np.testing.assert_array_equal(got, want)
        a = ACTIONS[k:k + n]
        obs, r, term, trunc, _ = vec.step(a)
        assert vec.observation_space.contains(obs)
        out = [e.step(a[i]) for i, e in enumerate(singles)]
        ref = [o[0] for o in out]
        np.testing.assert_array_equal(r, [o[1] for o in out])
        if term.any():
            break


def test_sb3_vec_env_passes_dict_observations_and_terminal_observations():
    from agents.vec_env import BridgeWalkVecEnv

    venv = BridgeWalkVecEnv(2, observation="dict", residual=False)
    venv.seed(0)
    obs = venv.reset()
    assert set(obs) == set(venv.observation_space.spaces) and obs["torso"].shape == (2, 5)
    for _ in range(200):  # no torque: both walkers fall within a second
        obs, rewards, dones, infos = venv.step(np.zeros((2, 6)))
        if dones.any():
            break
    assert dones.any()
    i = int(np.flatnonzero(dones)[0])
    term = infos[i]["terminal_observation"]
    assert isinstance(term, dict) and term["torso"].shape == (5,)
    assert not np.array_equal(term["torso"], obs["torso"][i])  # the last state, not the reset one


def test_a_pedestrian_walks_the_env_and_is_reported():
    ped = {"mass": 90.0, "height": 1.70}
    env = gym.make("BridgeWalk-v0", pedestrian=ped)
    _, info = env.reset(seed=3)
    assert info["pedestrian"]["mass"] == 90.0 and info["pedestrian"]["height"] == 1.70
    inner = env.unwrapped
    assert inner.sim.body.config.body_mass == 90.0
    # the residual limit scales with the pedestrian's joint-torque limits (m g L)
    ref = BridgeWalkEnv()
    assert inner.residual_limit[0] == pytest.approx(ref.residual_limit[0] * (90 / 75) * (1.70 / 1.80))
    obs, _ = _run(inner, actions=np.zeros((30, 6)))
    assert len(obs) == 31 and np.all(np.isfinite(obs))
    # the reference pedestrian is the default env bit for bit
    a, _ = _run(BridgeWalkEnv(pedestrian={"mass": 75.0, "height": 1.80}))
    b, _ = _run(ref)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))


@pytest.mark.parametrize("ped, message", [({"mass": 300}, r"pedestrian.mass \(kg\) must lie in"),
                                          ({"weight": 80}, "unknown pedestrian key"),
                                          ({"pace": 2.38, "height": 2.0}, "outside the normal gait family")])
def test_bad_pedestrians_are_refused_at_make(ped, message):
    with pytest.raises(ValueError, match=message):
        gym.make("BridgeWalk-v0", pedestrian=ped)


def test_a_population_draws_the_walker_per_episode():
    from bridgewalk_env.gait.family import GaitFamily

    env = BridgeWalkEnv(randomization={"population": {}}, privileged=True, force_units="body_weight")
    assert env.observation_space.shape == (47,) and env.observation_names[44:] == (
        "pedestrian_mass", "pedestrian_height", "pedestrian_pace")
    family = GaitFamily.load("normal")
    seen = []
    for seed in range(3):
        obs, info = env.reset(seed=seed)
        ped = info["pedestrian"]
        lo, hi = family.pace_range(ped["height"])
        assert lo <= ped["pace"] <= hi
        assert np.allclose(obs[44:], [ped["mass"], ped["height"], ped["pace"]], rtol=1e-6)
        assert env.sim.body.config.body_mass == pytest.approx(ped["mass"], rel=1e-12)
        obs, *_ = env.step(np.zeros(6))
        assert np.all(np.isfinite(obs))
        # forces in this walker's own body weights
        weight = env.sim.body.weight
        assert weight == pytest.approx(ped["mass"] * 9.81)
        assert np.allclose(obs[31:39] * weight, env.batch.grf[0].ravel(), rtol=1e-6, atol=1e-3)
        seen.append(ped["mass"])
    assert len(set(seen)) == 3
    again, info = env.reset(seed=1)
    assert info["pedestrian"]["mass"] == seen[1]  # seeded


def test_population_and_vector_env_and_refusals():
    v = BridgeWalkVectorEnv(2, randomization={"population": {}})
    _, infos = v.reset(seed=[1, 2])
    single = [BridgeWalkEnv(randomization={"population": {}}).reset(seed=s)[1]["pedestrian"]["mass"] for s in (1, 2)]
    assert list(infos["pedestrian_mass"]) == single
    with pytest.raises(ConfigError, match="not both"):
        load_env_config(None, pedestrian={"mass": 80}, randomization={"population": {}})
    with pytest.raises(ConfigError, match="pace_sd"):
        load_env_config(None, randomization={"population": {"pace_sd": -1}})
    with pytest.raises(ConfigError, match="unknown key"):
        load_env_config(None, randomization={"population": {"weight_mean": 80}})

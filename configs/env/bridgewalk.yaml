# BridgeWalk-v0: the Gymnasium environment (bridgewalk_env/envs/bridgewalk.py, docs/env.md).
# Every number: unit; reason. Keyword arguments of gym.make("BridgeWalk-v0", ...) override
# these keys (nested mappings are merged one level deep).

gait: normal            # -; shipped optimised gait the baseline tracks (configs/gait/normal.yaml)
dt: 0.001               # s; physics substep (the simulator's default, dynamics/body_sim.py)
ctrl_dt: 0.01           # s; one env step = ctrl_dt / dt substeps; render_fps = 1 / ctrl_dt
approach: 1.1           # m; rigid approach walked before the deck (2 footsteps of 0.55 m)
success_margin: 0.3     # m; a crossing is complete when the torso COM passes deck_end + this
perturb: true           # -; seeded start perturbation: joints ±2°, torso velocity ±0.05 m/s (sim/simulator.py)
privileged: false       # -; append deck displacement/velocity under the feet and the compliance to the observation
force_units: newton     # newton | body_weight; contact forces in the observation in N, or in body weights
                        # (N / (m g), 735.75 N for the default 75 kg walker): O(1) beside the angles. The
                        # suite's new ids (envs/registration.py) use body_weight; BridgeWalk-v0 keeps newton
observation: flat       # flat | dict; one Box, or a Dict of the named blocks of observation_structure
                        # (torso, joint_angles, ..., contact_forces[, bridge]) that concatenate to the flat vector
residual: true          # true: the action is a residual on the baseline torque (x residual_limit);
                        # false: the whole joint torque, a x torque limit (hip 250, knee 250, ankle 200 N m),
                        # no baseline torque (residual_fraction unused)

# Residual-torque limit per joint as a fraction of the baseline's joint-torque limit
# (configs/control/baseline.yaml: hip 250, knee 250, ankle 200 N m) -> 75, 75, 60 N m.
# Order hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l.
residual_fraction: [0.3, 0.3, 0.3, 0.3, 0.3, 0.3]   # -

# Who walks, in every episode: {mass: kg, height: m, pace: Hz}, each optional (45-120 kg,
# 1.50-2.00 m, 1.5-2.4 Hz walkable by the gait family at that height; docs/pedestrians.md).
# null: the shipped 75-kg, 1.80-m walker (bit for bit the same as {mass: 75, height: 1.8}).
pedestrian: null

# Bridge drawn per episode. parameter: compliance (c, -) or first_frequency (f1, Hz);
# distribution: log_uniform or uniform over [low, high].
# Default: log-uniform compliance from the nominal bridge (c = 1, f1 = 10.09 Hz) to c = 1000
# (f1 = 0.32 Hz, the softest allowed bridge), several times the baseline's critical compliance
# (the largest c up to which it completes >= 90 % of 20 seeded perturbed crossings; its value
# is in pretrained/report.json, written by `python evaluate.py`), so a good part of the range
# is one the baseline cannot walk reliably. The range passes the pacing resonances
# f1 = i f_p on the way (the heel-pad baseline's margin ends at the first of them;
# docs/env.md "Compliance range", re-derived 2026-12-17). Revisit when the baseline changes.
randomization:
  parameter: compliance   # compliance | first_frequency
  distribution: log_uniform  # log_uniform | uniform
  low: 1.0                # - (or Hz)
  high: 1000.0            # - (or Hz)
  # Who walks, drawn per episode after the bridge (opt-in; docs/pedestrians.md): null, or a
  # population {mass_mean: 75, mass_sd: 15, height_mean: 1.75, height_sd: 0.10, pace_mean:
  # 1.87, pace_sd: 0.19} (each key optional; these are the defaults: kg lognormal, m and Hz
  # normal, DATA.md "Pedestrian populations"), truncated to the pedestrian ranges and the
  # pace to what the gait family walks at the drawn height. With privileged: true the
  # observation gains the drawn mass, height and pace (entries 44-46).
  population: null

# Reward r = sum of the terms (each reported as info["reward_<name>"]); see the env docstring.
reward:
  progress: 1.0           # per step at the planned speed (dx / (v_plan ctrl_dt)); Walker2d-v5 forward weight
  progress_cap: 1.5       # -; progress counted up to this multiple of the planned speed (no lunging)
  upright: 1.0            # per rad^2 of torso pitch (45 deg fall limit -> 0.62 per step at the limit)
  alive: 1.0              # per healthy step (Walker2d-v5 healthy_reward)
  effort: 0.1             # per unit mean squared normalised residual (a in [-1, 1])
  tracking: 1.0           # per rad^2 mean squared joint-angle error against the plan
  success: 50.0           # once, on the step that completes the crossing

render:
  width: 720              # px
  height: 480             # px
  deflection_scale: null  # -; deck deflection drawn x this; null = per compliance, the walker's static sag drawn as ~10 cm (x500 at c = 1, x2 at c = 400)
  window: 4.0             # m; width of the view following the walker

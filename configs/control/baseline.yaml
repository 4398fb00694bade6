# Baseline controller (paper eq. 13 + documented balance terms), per gait.
# u = u_ff(phase) + Kp (psi_des - psi) + Kd (psid_des - psid) + balance, clipped at the limits.
# Torque limits: maximum voluntary isometric joint torques of adults, hip/knee/ankle
# extensors ~150-300 N m (Anderson, Madigan & Nussbaum 2007, J. Biomech. 40:3105; DATA.md).
# Gains and balance terms: tuned by differential evolution on rigid ground
# (bridgewalk_env/sim/tune.py::robustness: fraction of 20 footsteps walked from the
# nominal start and 6 seeded perturbed starts (legs-together: 3), x footstep-length factor x soft-landing
# factor (x speed and support factors for the latest normal round); DE seed 0, popsize 6,
# 12 generations, started from the previous gains), with the world-frame swing-hip rate reference.
# normal: tuned for the plan re-optimised with the support term over two footsteps
# (`bridgewalk gait tune --gait normal --maxiter 15 --popsize 6 --seed 0`, started from the
# previous gains; robustness 0.884, 430 s on one core; the factors above plus a support
# factor: 1 while the vertical ground force stays above 0.25 BW, 0 at no load).
# legs-together: tuned for the plan of 2026-12-12 (template with the hip ahead of the joined
# feet, judged over four footsteps) with the graded score (each factor exp(-3 d) instead of
# max(0, 1 - d)), 3 perturbed starts, and the torso held at the plan's pitch (plan_torso: the
# plan rocks the torso +-3.6 deg under inverse dynamics; held upright, the swing leg swung
# 4 deg off its planned world angle, the toe hit the ground 0.15 s early and every gain set
# fell within 20 footsteps): `bridgewalk gait tune --gait legs-together --graded --maxiter 20
# --popsize 8 --seed 4 --starts 3 --workers -1` from the previous plan's gains (robustness
# 0.732, 783 s on two cores).
normal:
  # knee-band: gains tune_knee_k5 (tools/walker_load/tune_bounded.py, plan knee_k5, kp_knee 150-500,
  # kd_knee 2-40, seed 1, robustness 0.592 -> 0.726) for plan knee_b2, the feed-forward without the
  # double-support squeeze (tools/walker_load/README.md, "The knee band")
  feedforward_from: 3
  feedforward_double_support: load
  kp: {hip: 1721.7357342732057, knee: 406.9625666158397, ankle: 620.7455115613071}   # N m/rad
  kd: {hip: 116.36702673784364, knee: 11.784544852300545, ankle: 50.47208140291609}  # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 1285.5032396535403         # N m/rad
    torso_kd: 76.4186841275574           # N m s/rad
    swing_velocity_gain: 0.0059541610251395705  # rad per m/s
    double_support_lead: 0.2    # the leading leg takes the torso once it carries this share of the load
normal_q9:
  # the gains the normal family's anchors a165, a201 and a223 were built with and are walked with
  # (gait/data/family.json), and the q9 walker's: walker-load branch, gains tune_q8_split1 for plan q9 (robustness 0.400 -> 0.603), the feed-forward without the double-support squeeze
  feedforward_from: 3
  feedforward_double_support: load
  kp: {hip: 1497.1029, knee: 464.3873, ankle: 772.8570}   # N m/rad
  kd: {hip: 66.9698, knee: 4.9326, ankle: 57.4412}       # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 1359.3977         # N m/rad
    torso_kd: 97.4617          # N m s/rad
    swing_velocity_gain: 0.1545 # rad per m/s
    double_support_lead: 0.2    # the leading leg takes the torso once it carries this share of the load
normal_k155:
  # the knee-band family's slow anchor normal_k155 (gait/data/family.json): tools/walker_load/tune_bounded.py
  # for its source plan (PLAN=normal_k150_closed2, FF_DS=load, kp_knee 150-500, kd_knee 2-40, seed 0,
  # 10 generations, 417 s on one core; robustness 0.060 -> 0.620 from the normal gains;
  # tools/family/README.md, "The knee-band family")
  feedforward_from: 3
  feedforward_double_support: load
  kp: {hip: 933.2674315717236, knee: 480.0235352337812, ankle: 82.17091675759877}   # N m/rad
  kd: {hip: 95.80443992157345, knee: 29.169636339964708, ankle: 59.309043570712}    # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 898.0214242796667          # N m/rad
    torso_kd: 51.75242301389049          # N m s/rad
    swing_velocity_gain: 0.343494473780376  # rad per m/s
    double_support_lead: 0.2    # the leading leg takes the torso once it carries this share of the load
legs_together:
  # walker-load branch: plan lt5, feed-forward from a steady stride; `tune_lt.sh 6` from tune_lt3's gains
  feedforward_from: 2
  kp: {hip: 951.7502, knee: 3422.1900, ankle: 1180.0770}   # N m/rad
  kd: {hip: 31.4515, knee: 9.5685, ankle: 12.3320}       # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 1136.2502         # N m/rad
    torso_kd: 36.6443          # N m s/rad
    swing_velocity_gain: 0.0016 # rad per m/s
    plan_torso: true            # hold the torso at the plan's pitch (inverse dynamics), not upright
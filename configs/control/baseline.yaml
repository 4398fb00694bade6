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
  # walker-load branch: plan p13 (template with people_load, one DE round) on the heel pad,
  # double support by roles; `LOAD=--load bash tools/walker_load/tune.sh 15` (graded, load
  # factor, 4 perturbed starts, 16 footsteps, 12 generations, from tune14's gains): score
  # 0.052 -> 0.519, 320 s on two cores
  kp: {hip: 1748.9042, knee: 1146.8044, ankle: 476.3593}   # N m/rad
  kd: {hip: 76.2983, knee: 28.9643, ankle: 57.4026}       # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 955.0016         # N m/rad
    torso_kd: 97.8039          # N m s/rad
    swing_velocity_gain: 0.0395 # rad per m/s
    double_support_lead: 0.2    # the leading leg takes the torso once it carries this share of the load
legs_together:
  # walker-load branch: plan lt5 (template with pad_compression, force_through_com,
  # share_hold 0.5 holding the tap, n_points 32, lead double support 0.08 stride; a DE round
  # kept it) on the heel pad; `MAXITER=12 bash tools/walker_load/tune_lt.sh 3` (graded, 3
  # perturbed starts, 16 footsteps, from lt4's gains): score 0.239 -> 0.693, 290 s on two cores
  kp: {hip: 967.4694, knee: 2190.3271, ankle: 684.8687}    # N m/rad
  kd: {hip: 59.7760, knee: 105.5096, ankle: 5.5914}        # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 989.1122         # N m/rad
    torso_kd: 121.5757          # N m s/rad
    swing_velocity_gain: 0.1756 # rad per m/s
    plan_torso: true            # hold the torso at the plan's pitch (inverse dynamics), not upright

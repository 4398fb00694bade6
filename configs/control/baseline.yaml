# Baseline controller (paper eq. 13 + documented balance terms), per gait.
# u = u_ff(phase) + Kp (psi_des - psi) + Kd (psid_des - psid) + balance, clipped at the limits.
# Torque limits: maximum voluntary isometric joint torques of adults, hip/knee/ankle
# extensors ~150-300 N m (Anderson, Madigan & Nussbaum 2007, J. Biomech. 40:3105; DATA.md).
# Gains and balance terms: tuned by differential evolution on rigid ground
# (bridgewalk_env/control/tune.py::robustness: fraction of 20 footsteps walked from the
# nominal start and 6 seeded perturbed starts (legs-together: 3), x footstep-length factor x soft-landing
# factor (x speed and support factors for the latest normal round); DE seed 0, popsize 6,
# 12 generations, started from the previous gains), with the world-frame swing-hip rate reference.
# normal: tuned for the plan re-optimised with the support term over two footsteps
# (`bridgewalk gait tune --gait normal --maxiter 15 --popsize 6 --seed 0`, started from the
# previous gains; robustness 0.884, 430 s on one core; the factors above plus a support
# factor: 1 while the vertical ground force stays above 0.25 BW, 0 at no load).
normal:
  kp: {hip: 1329.5174, knee: 1169.6506, ankle: 495.4586}   # N m/rad
  kd: {hip: 19.3608, knee: 105.1682, ankle: 17.3403}       # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 1028.1709         # N m/rad: torso pitch held upright through the loaded hips
    torso_kd: 92.5517          # N m s/rad
    swing_velocity_gain: 0.2947 # rad per m/s: swing-hip target + c_v (v_COM - v_plan) (SIMBICON)
legs_together:
  kp: {hip: 948.7939, knee: 605.7379, ankle: 809.4480}
  kd: {hip: 15.2305, knee: 48.7609, ankle: 45.7638}
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}
  balance:
    torso_kp: 1490.5974
    torso_kd: 102.8730
    swing_velocity_gain: 0.1228

# Baseline controller (paper eq. 13 + documented balance terms), per gait.
# u = u_ff(phase) + Kp (psi_des - psi) + Kd (psid_des - psid) + balance, clipped at the limits.
# Torque limits: maximum voluntary isometric joint torques of adults, hip/knee/ankle
# extensors ~150-300 N m (Anderson, Madigan & Nussbaum 2007, J. Biomech. 40:3105; DATA.md).
# Gains and balance terms: tuned by differential evolution on rigid ground
# (bridgewalk_env/control/tune.py::robustness: fraction of 20 footsteps walked from the
# nominal start and 3 seeded perturbed starts, x footstep-length factor x soft-landing
# factor; DE seed 0, popsize 6, 12 generations, started from the previous gains), with
# the world-frame swing-hip rate reference.
# normal: re-tuned for the revised normal plan (gait-normative branch): two rounds of
# popsize 6 x 12 generations (DE seeds 0 then 1), the first started from the previous gains.
normal:
  kp: {hip: 579.9, knee: 397.1, ankle: 293.8}        # N m/rad
  kd: {hip: 11.48, knee: 114.0, ankle: 11.76}        # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 280.9            # N m/rad: torso pitch held upright through the loaded hips
    torso_kd: 119.4            # N m s/rad
    swing_velocity_gain: 0.002301 # rad per m/s: swing-hip target + c_v (v_COM - v_plan) (SIMBICON)
legs_together:
  kp: {hip: 267.1, knee: 1134.1, ankle: 760.4}
  kd: {hip: 48.69, knee: 64.75, ankle: 54.06}
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}
  balance:
    torso_kp: 421.1
    torso_kd: 66.99
    swing_velocity_gain: 0.263

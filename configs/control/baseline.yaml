# Baseline controller (paper eq. 13 + documented balance terms), per gait.
# u = u_ff(phase) + Kp (psi_des - psi) + Kd (psid_des - psid) + balance, clipped at the limits.
# Torque limits: maximum voluntary isometric joint torques of adults, hip/knee/ankle
# extensors ~150-300 N m (Anderson, Madigan & Nussbaum 2007, J. Biomech. 40:3105; DATA.md).
# Gains and balance terms: tuned by differential evolution on rigid ground
# (bridgewalk_env/control/tune.py::robustness: fraction of 20 footsteps walked from the
# nominal start and 6 seeded perturbed starts, x footstep-length factor x soft-landing
# factor (x speed factor for the latest normal round); DE seed 0, popsize 6, 12 generations,
# started from the previous gains), with the world-frame swing-hip rate reference.
# normal: re-tuned for the revised normal plan (gait-normative branch): two rounds of
# popsize 6 x 12 generations (DE seeds 0 then 1), the first started from the previous gains;
# then, after the plan's touchdown phase was corrected (0 -> 0.098, where the optimised plan
# lands under inverse dynamics), one round (DE seed 0, popsize 6 x 12 generations, started
# from those gains) with the stricter soft-landing factor (0 at 2.0 BW) and the speed factor.
normal:
  kp: {hip: 990.2967, knee: 630.6867, ankle: 370.0129}   # N m/rad
  kd: {hip: 54.3588, knee: 81.6562, ankle: 5.0173}       # N m s/rad
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}  # N m
  balance:
    torso_kp: 838.1116         # N m/rad: torso pitch held upright through the loaded hips
    torso_kd: 41.3194          # N m s/rad
    swing_velocity_gain: 0.2817 # rad per m/s: swing-hip target + c_v (v_COM - v_plan) (SIMBICON)
legs_together:
  kp: {hip: 267.1, knee: 1134.1, ankle: 760.4}
  kd: {hip: 48.69, knee: 64.75, ankle: 54.06}
  torque_limit: {hip: 250.0, knee: 250.0, ankle: 200.0}
  balance:
    torso_kp: 421.1
    torso_kd: 66.99
    swing_velocity_gain: 0.263

# "legs-together" gait (the trailing foot is brought beside the leading one, then the
# next step; paper Fig. 10): kinematic template giving the initial supporting points.
# The joining foot taps the ground beside the stance foot and leads the next step, so a
# stance leg carries the body alone from the other foot's join to its lead landing
# (0.4 stride): a slow walk with a long single support, whose hip slows as it vaults
# over the stance foot (speed_swing) instead of moving at a constant speed.
step_time: 0.9           # s per footstep (two swings per footstep: a slow step-to gait)
step_length: 0.55        # m, the bridge panel a: both feet land on the same deck node
n_points: 20             # supporting points per joint per stride (eq. 11)
swings:                  # right leg: leads in the first footstep, joins in the second
  - [0.04, 0.22, 1.0]
  - [0.82, 1.00, 1.0]
heel_pitch_deg: 5.0
toe_pitch_deg: -55.0     # the trailing heel lifts while the leading foot lands
heel_rocker: 0.03
toe_rocker: 0.20
lift: 0.04               # m
stance_knee_deg: 0.0
# hip height: one bob per footstep (2 harmonics per stride, as in the normal gait), highest
# with the feet together, scaled 1.5x (≈ 5 cm peak to peak)
hip_harmonics: 2
bob_scale: 1.5
# hip forward speed 0.61 m/s ± 15 %, slowest with the feet together (top of the vault):
# under inverse dynamics the constant-speed template fell within a stride (J 835), this
# one walks (J 86; with the earlier heel rise and straight stance knee below, 36.7)
speed_swing: 0.15
slow_phase: 0.0

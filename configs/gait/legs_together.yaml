# "legs-together" gait (the trailing foot is brought beside the leading one, then the
# next step; paper Fig. 10): kinematic template giving the initial supporting points.
# The joining foot taps the ground beside the stance foot and leads the next step, so a
# stance leg carries the body alone from the other foot's join to its lead landing
# (0.4 stride): a slow walk with a long single support, whose hip slows as it vaults
# over the stance foot (speed_swing) instead of moving at a constant speed.
step_time: 0.9           # s per footstep (two swings per footstep: a slow step-to gait)
step_length: 0.55        # m, the bridge panel a: both feet land on the same deck node
n_points: 32             # supporting points per joint per stride (eq. 11): 20 left the quick
                         # swings and the tap to the spline's overshoot (slip 25 cm under ID; 32: 12 cm)
swings:                  # right leg: leads in the first footstep, joins in the second
  - [0.08, 0.22, 1.0]    # (heel pad: the joining foot stands 0.14 stride = 0.25 s beside the
  - [0.80, 0.94, 1.0]    # other before it leads, and the lead double support is 0.08 stride)
heel_pitch_deg: 2.0
toe_pitch_deg: -55.0     # the trailing heel lifts while the leading foot lands
heel_rocker: 0.03
toe_rocker: 0.20
lift: 0.05               # m
lift_peak: 0.4           # the ankle is highest early in the swing (clears the stance foot)
stance_knee_deg: 0.0
# the hip is 0.11 a ahead of the feet when they are together (the body vaults past the
# stance foot while the other is brought beside it): the trailing hip extends ~8 deg at
# the lead landing (hip over the feet: it never extended, the stance knee crouched 25-35)
hip_lead: 0.11
# hip height: one bob per footstep (2 harmonics per stride, as in the normal gait), highest
# over the stance foot; on the paper foot scaled 2x (≈ 3 cm peak to peak), on the heel pad
# with pad_compression that crouched the stance knee to -42 deg (ankle 24 deg): as smoothed
hip_harmonics: 2
bob_scale: 1.0
# hip forward speed 0.61 m/s ± 20 %, slowest just before the feet come together (top of
# the vault): under inverse dynamics the constant-speed template fell within a stride
speed_swing: 0.2
slow_phase: 0.94
pad_compression: true
force_through_com: true
share_hold: 0.5

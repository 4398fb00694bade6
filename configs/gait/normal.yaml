# "normal" gait (without putting the legs together): kinematic template of observed
# walking (bridgewalk_env/gait/template.py) that gives the initial supporting points.
step_time: 0.55          # s per footstep: 109 steps/min (Perry/Winter: 100-120; DATA.md)
step_length: 0.55        # m, the bridge panel a (paper, section 3)
n_points: 16             # supporting points per joint per stride (eq. 11)
swings:                  # (start, end, advance in step lengths), stride phase of the right leg
  - [0.60, 1.00, 2.0]    # stance 60 % / swing 40 % of the stride (Perry; DATA.md)
heel_pitch_deg: 8.0      # foot toes-up at heel strike (ankle near neutral, shank forward)
toe_pitch_deg: -50.0     # foot heel-up at toe-off (≈ 15-20° plantarflexion on a shank ≈ 35° back)
heel_rocker: 0.06        # stride phase from heel strike to foot flat (loading response ≈ 0-10 %)
toe_rocker: 0.18         # heel-off (≈ 42 %) to toe-off (60 %)
lift: 0.06               # m, peak ankle lift in swing (toe clearance ≈ 1-2 cm)
stance_knee_deg: 4.0     # knee flexion of the leg carrying the hip: heel strike ≈ 0-5° (Perry; DATA.md)
# hip height: one bob per footstep (the fundamental only: 2 harmonics per stride), its
# variation scaled 1.5x before it is lowered to reach: ≈ 30 mm peak to peak (COM bob of
# slow walking ≈ 3-5 cm, Winter), so the stance knee flexes ≈ 17° in loading response
# (DATA.md: 15-20°) and straightens to ≈ 10° in mid-stance instead of staying at ≈ 21°
hip_harmonics: 2
bob_scale: 1.5
# swing: the ankle lift peaks early (u = 0.35; the foot clears in early swing while the
# knee flexes) and the ankle descends onto the heel on a smoothstep (no vertical speed at
# touchdown): late-swing hip flexion 38 -> 32° (DATA.md: 20-30° at heel strike) and the
# planned heel strike 1.97 -> 1.61 body weights under inverse dynamics
lift_peak: 0.35
smooth_descent: true
pad_compression: true
force_through_com: true
# the body's vertical load is people's: each foot carries the normative per-foot force at
# the same fraction of its stance (Gutenberg Gait Database, normative/README.md), the COM's
# vertical path is the double integral of their sum (hip_harmonics, bob_scale unused):
# under inverse dynamics J (round weights) 4.11 -> 2.27, grf_shape 1.15 -> 0.41, bob 4.0 cm
people_load: true

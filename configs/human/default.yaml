# Planar 9-DOF human body: anthropometry and foot contact.
# Every number: unit and source. Fractions are of body mass M or of height H.

body_mass: 75.0          # kg; the gait2d reference subject ("Winter's book for 75 kg and 1.8 m")
height: 1.80             # m;  idem
gravity: 9.81            # m/s^2; standard gravity (rounded, as in the paper's models)

# Winter, Biomechanics and Motor Control of Human Movement (Dempster data), Table 4.1:
#   mass_fraction      segment mass / M
#   com_fraction       COM distance from the proximal end / segment length
#   gyration_fraction  radius of gyration about the COM / segment length
#   length_fraction    segment length / H (Winter Fig. 4.1)
segments:
  torso:   # HAT: head-arms-trunk, greater trochanter -> glenohumeral joint
    mass_fraction: 0.678
    com_fraction: 0.626
    gyration_fraction: 0.496
    length_fraction: 0.288   # hip 0.530 H to shoulder 0.818 H (Winter Fig. 4.1); approximate
  thigh:   # greater trochanter -> knee
    mass_fraction: 0.100
    com_fraction: 0.433
    gyration_fraction: 0.323
    length_fraction: 0.245
  shank:   # knee -> medial malleolus
    mass_fraction: 0.0465
    com_fraction: 0.433
    gyration_fraction: 0.302
    length_fraction: 0.246
  foot:    # lateral malleolus -> 2nd metatarsal head; gyration uses foot length 0.152 H,
           # which reproduces gait2d's 0.0184 kg m^2 for 75 kg / 1.8 m
    mass_fraction: 0.0145
    com_fraction: 0.50
    gyration_fraction: 0.475
    length_fraction: 0.152

# Foot geometry relative to the ankle joint (x forward, y up), as fractions of H.
foot:
  ankle_height_fraction: 0.0389   # 0.07 m for H = 1.8 m: gait2d contact points' -0.07 m; Winter Fig. 4.1 0.039 H
  heel_fraction: 0.0333           # heel contact 0.06 m behind the ankle for H = 1.8 m (gait2d)
  toe_fraction: 0.0833            # toe contact (metatarsal heads) 0.15 m ahead (gait2d)

# Foot-ground contact, per contact point (heel and toe of each foot): paper eqs. 4-6.
contact:
  stiffness: 4.0e4        # N/m, k in eq. 4, per point: 80 kN/m per foot (two points), Geyer & Herr
                          # 2010's ~78.5 kN/m per foot (BW / 0.01 m): 9 mm under body weight on one
                          # foot, heel pad and shoe. At 1e5 (3.7 mm) the load sharing of double
                          # support hung on millimetres of leg geometry and the plan hopped
  damping: 0.0            # N s/m, b in eq. 4: none; the damping is Hunt-Crossley's (below), so a
                          # landing heel feels no force jump (b v at first touch: the paper's
                          # b = 3000 gave ~4.7 kN in the first millisecond of a 1-cm drop)
  friction: 1.0           # Coulomb mu in eq. 5 (Ackermann & van den Bogert 2010; gait2d)
  slip_velocity: 0.01     # m/s, v0: edge of the linear zone of eq. 6, g = 1/v0 keeps R_x
                          # continuous (Ackermann & van den Bogert 2010 / gait2d v0)
  hunt_crossley: 0.85     # s/m, c_hc: damping c_hc x spring force (Hunt & Crossley 1975), gait2d's
                          # value (Ackermann & van den Bogert 2010); 0 with damping > 0 = the
                          # paper's linear law, still available (dynamics/contact.py)

# Sagittal range of motion, degrees, in the model's signs (hip flexion +, knee flexion -,
# ankle dorsiflexion +): normal active ROM of adult men, Roaas & Andersson 1982,
# Acta Orthop. Scand. 53:205-208 (hip flexion ~120, extension ~10-20; knee flexion ~140,
# no hyperextension beyond ~5; ankle dorsiflexion ~20, plantarflexion ~40-50).
joint_limits_deg:
  hip: [-20.0, 120.0]
  knee: [-140.0, 5.0]
  ankle: [-45.0, 20.0]

# Reference data of the seed paper "Advanced Calculation Model of V-Belt
# Temperature Field" used by the thermal-loads model and its tests.
#
# Provenance: transcribed from the paper's Tables I, II, IV, V, VI, VIII and
# section III (equations 2-8). Units are written in every key. Known defects of
# the paper and the readings adopted here:
#  - Table II prints the belt specific heat as "1.9"; 1900 J/(kg K) is the value
#    that reproduces the paper's heat partition alpha = 6.6 % (eq. 3, which is
#    printed with sums where products are meant: e = sqrt(lambda rho c)).
#  - Table VIII's Pf_bar is P_fn / (L_b L_f) without alpha (eq. 6 has alpha).
#  - Table VIII's h_b is eq. 4 evaluated at about 0.5075 x the driving pulley's
#    pitch-line speed (any factor in [0.5070, 0.5079] reproduces all printed
#    h_b values to their printed digits).
#  - A_b = 740 mm^2 is not the 17 x 13 mm section's area (about 160 mm^2).

driving_pulley:
  pitch_diameter_mm: 133.5        # Table I
pulley_material:                  # Table I
  conductivity_W_mK: 36.0
  density_kg_m3: 7800.0
  specific_heat_J_kgK: 460.0
belt:                             # Table II
  top_width_mm: 17.0
  height_mm: 13.0
  wedge_angle_deg: 40.0           # classical V-belt flank angle (not printed in the paper)
  conductivity_W_mK: 0.26
  density_kg_m3: 1300.0
  specific_heat_J_kgK: 1900.0     # printed "1.9"
test_ambient_C: 16.2              # section IV test conditions

section_III_constants:
  heat_partition_alpha: 0.066     # eq. (3), printed 6.6 %
  belt_length_Lb_mm: 3532.0
  friction_width_Lf_mm: 60.0
  section_area_Ab_mm2: 740.0
  convection_polynomial:          # h = k1 V^4 + k2 V^3 + k3 V^2 + k4 V + k5, V [m/s], h [W/(m^2 K)]
    k1: -6.93e-5
    k2: 7.14e-3
    k3: 0.252
    k4: 4.3
    k5: 1.7

# Table IV (driving speed) with Tables V/VI (heat sources computed with AVL
# Excite TD): external friction per pulley and internal friction [W].
cases:
  - {case: 1,  speed_rpm: 300,  driving_W: 12.22, tensioner_W: 0.19, driven1_W: 0.38, idler_W: 7.31, driven2_W: 4.99,  internal_W: 54.93}
  - {case: 2,  speed_rpm: 500,  driving_W: 21.14, tensioner_W: 0.13, driven1_W: 0.46, idler_W: 7.33, driven2_W: 7.84,  internal_W: 115.72}
  - {case: 3,  speed_rpm: 700,  driving_W: 33.28, tensioner_W: 0.16, driven1_W: 1.51, idler_W: 7.78, driven2_W: 10.62, internal_W: 187.07}
  - {case: 4,  speed_rpm: 900,  driving_W: 44.47, tensioner_W: 0.13, driven1_W: 2.35, idler_W: 9.06, driven2_W: 13.84, internal_W: 260.63}
  - {case: 5,  speed_rpm: 1100, driving_W: 62.14, tensioner_W: 0.46, driven1_W: 2.24, idler_W: 7.83, driven2_W: 18.99, internal_W: 374.85}
  - {case: 6,  speed_rpm: 600,  driving_W: 13.55, tensioner_W: 0.14, driven1_W: 0.96, idler_W: 8.15, driven2_W: 4.92,  internal_W: 147.89}
  - {case: 7,  speed_rpm: 600,  driving_W: 20.19, tensioner_W: 0.15, driven1_W: 0.99, idler_W: 8.39, driven2_W: 6.71,  internal_W: 148.29}
  - {case: 8,  speed_rpm: 600,  driving_W: 26.44, tensioner_W: 0.16, driven1_W: 0.93, idler_W: 7.89, driven2_W: 9.16,  internal_W: 150.59}
  - {case: 9,  speed_rpm: 600,  driving_W: 32.53, tensioner_W: 0.17, driven1_W: 0.96, idler_W: 7.75, driven2_W: 12.84, internal_W: 151.91}
  - {case: 10, speed_rpm: 600,  driving_W: 39.26, tensioner_W: 0.16, driven1_W: 0.92, idler_W: 7.63, driven2_W: 17.53, internal_W: 153.50}

# Table VIII: 2D equivalent thermal loads as printed.
# Pf_bar [W/m^2] (printed unit "W x m^2"), Ph_bar [W/m^3], h_b [W/(m^2 K)].
table_VIII:
  - {case: 1,  Pf_bar_W_m2: 118.4, Ph_bar_W_m3: 21016.7,  h_b_W_m2K: 6.57}
  - {case: 2,  Pf_bar_W_m2: 174.1, Ph_bar_W_m3: 44274.7,  h_b_W_m2K: 10.2}
  - {case: 3,  Pf_bar_W_m2: 251.7, Ph_bar_W_m3: 71573.4,  h_b_W_m2K: 14.0}
  - {case: 4,  Pf_bar_W_m2: 329.6, Ph_bar_W_m3: 99717.6,  h_b_W_m2K: 18.2}
  - {case: 5,  Pf_bar_W_m2: 432.5, Ph_bar_W_m3: 143418.5, h_b_W_m2K: 22.7}
  - {case: 6,  Pf_bar_W_m2: 130.8, Ph_bar_W_m3: 56583.1,  h_b_W_m2K: 12.1}
  - {case: 7,  Pf_bar_W_m2: 171.9, Ph_bar_W_m3: 56736.1,  h_b_W_m2K: 12.1}
  - {case: 8,  Pf_bar_W_m2: 210.4, Ph_bar_W_m3: 57616.1,  h_b_W_m2K: 12.1}
  - {case: 9,  Pf_bar_W_m2: 256.0, Ph_bar_W_m3: 58121.1,  h_b_W_m2K: 12.1}
  - {case: 10, Pf_bar_W_m2: 309.1, Ph_bar_W_m3: 58729.5,  h_b_W_m2K: 12.1}

# Fig. 17 (text only): steady temperature computed by the paper's model for
# the extreme case, 1480 rpm and 150 N m on driven2.
extreme_case: {speed_rpm: 1480, torque_Nm: 150, steady_temperature_C: 65.4}

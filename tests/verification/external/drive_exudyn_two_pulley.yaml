# Two-pulley drive with fixed centres and flat (ungrooved) contact, the drive
# of the comparison with an independent multibody code
# (docs/verification/exudyn_two_pulley.md, exudyn_two_pulley.py).
# Belt values of the 4LZ-6A (Table II readings); both pulleys at the pitch
# radii, the belt's pitch line on the rim (pitch_depth 0).
name: "two pulleys, flat, 700 mm"
route: ["driving", "driven"]
travel: counterclockwise
pulleys:
  - name: "driving"
    role: driving
    pitch_diameter: 133.5 mm
    centre: [0 mm, 0 mm]
    inertia: 0.01 kg m^2
    groove: flat
    wrap: inner
  - name: "driven"
    role: driven
    pitch_diameter: 168 mm
    centre: [700 mm, 0 mm]
    inertia: 0.01 kg m^2
    groove: flat
    wrap: inner
belt:
  section:
    shape: V
    top_width: 17 mm
    height: 13 mm
    wedge_angle: 40 deg
    pitch_depth: 0 mm
  # unstretched length: the 1874.020 mm tangent path at 300 N installed
  # tension, L0 = L / (1 + T/EA)
  pitch_length: 1873.3511 mm
  EA: 840000 N
  EI: 0.08 N m^2
  linear_density: 0.6 kg/m
  axial_damping: 12 N s
  bending_damping: 0.0001 N m^2 s
  thermal:
    conductivity: 0.26 W/(m K)
    density: 1300 kg/m^3
    specific_heat: 1900 J/(kg K)
contact:
  stiffness: 4000 N/mm^1.5
  exponent: 1.5
  damping: 50000 N s/m
  damping_depth: 0.1 mm
  reference_spacing: 17.66 mm
  friction_coefficient: 0.3
  stiction_velocity: 1 mm/s

# Table IV of the seed paper (single-factor test conditions) plus the extreme
# case of Fig. 17 (1480 rpm, 150 N m). Tension: Table IV's 120 N "tension
# force", read as the slack-span tension the tensioner maintains (docs/model/layout.md).
# `losses` carries the paper's Tables V/VI heat sources (computed there with a
# commercial timing-drive code) so that the thermal stage can also be run on
# them (belt_sim --losses given); the extreme case has no published losses.
title: 4LZ-6A single-factor study (paper Table IV) and extreme case
drive: drive_4lz6a.yaml
# The loss-model parameters fitted to the Tables V/VI losses below
# (docs/model/calibration.md; regenerate with
# `belt_sim calibrate --case data/table4.yaml --out data/calibration --no-plot`).
calibration: calibration/calibration.yaml
# Stage settings of the main job (docs/input_format.md; command-line options
# override them). The loss source is the belt-chain model (docs/model/dynamics.md),
# solved for its steady running state directly (method: steady, KINSOL
# Newton on the Eulerian chain at 3 mm node spacing, 1178 nodes: about a
# second per case of Table IV, 15-20 s for the extreme case). `--dynamics-method
# transient` time-steps the same model
# to steady state instead (200 nodes, 20-45 s per case, several minutes for the
# table with --jobs 2; see bench_dynamics); `--losses quasi_static` uses the
# quasi-static belt theory (creep plus the hysteresis model, docs/model/losses.md,
# milliseconds per case) and `--losses given` the paper's Tables V/VI.
settings:
  losses: dynamics
  load_profile: physical
  dynamics:
    method: steady
    steady_node_spacing: 3 mm
    # In the reconstructed layout the span tensioner -> driven2 passes inside
    # driven1's pitch circle (layout warning); contact is restricted to the
    # wrap arcs so that span does not ride on driven1.
    contact_on_wraps_only: true
    initial_spin: true
    # The belt starts at speed from the loaded running state (torque-balance
    # span tensions, creep-theory wrap profiles), loads acting from t = 0:
    # no start-up slip to wait out (the extreme case settles in 4
    # revolutions instead of 9).
    initial_loaded: true
defaults:
  tension: 120 N
  tension_meaning: slack_span
cases:
  - id: 1
    speed: 300 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:   # paper Table V
      external: {driving: 12.22 W, tensioner: 0.19 W, driven1: 0.38 W, idler: 7.31 W, driven2: 4.99 W}
      internal: 54.93 W
  - id: 2
    speed: 500 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:   # paper Table V
      external: {driving: 21.14 W, tensioner: 0.13 W, driven1: 0.46 W, idler: 7.33 W, driven2: 7.84 W}
      internal: 115.72 W
  - id: 3
    speed: 700 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:   # paper Table V
      external: {driving: 33.28 W, tensioner: 0.16 W, driven1: 1.51 W, idler: 7.78 W, driven2: 10.62 W}
      internal: 187.07 W
  - id: 4
    speed: 900 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:   # paper Table V
      external: {driving: 44.47 W, tensioner: 0.13 W, driven1: 2.35 W, idler: 9.06 W, driven2: 13.84 W}
      internal: 260.63 W
  - id: 5
    speed: 1100 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:   # paper Table V
      external: {driving: 62.14 W, tensioner: 0.46 W, driven1: 2.24 W, idler: 7.83 W, driven2: 18.99 W}
      internal: 374.85 W
  - id: 6
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 10 N m}
    losses:   # paper Table VI
      external: {driving: 13.55 W, tensioner: 0.14 W, driven1: 0.96 W, idler: 8.15 W, driven2: 4.92 W}
      internal: 147.89 W
  - id: 7
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 30 N m}
    losses:   # paper Table VI
      external: {driving: 20.19 W, tensioner: 0.15 W, driven1: 0.99 W, idler: 8.39 W, driven2: 6.71 W}
      internal: 148.29 W
  - id: 8
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 50 N m}
    losses:   # paper Table VI
      external: {driving: 26.44 W, tensioner: 0.16 W, driven1: 0.93 W, idler: 7.89 W, driven2: 9.16 W}
      internal: 150.59 W
  - id: 9
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 70 N m}
    losses:   # paper Table VI
      external: {driving: 32.53 W, tensioner: 0.17 W, driven1: 0.96 W, idler: 7.75 W, driven2: 12.84 W}
      internal: 151.91 W
  - id: 10
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 90 N m}
    losses:   # paper Table VI
      external: {driving: 39.26 W, tensioner: 0.16 W, driven1: 0.92 W, idler: 7.63 W, driven2: 17.53 W}
      internal: 153.5 W
  - id: extreme   # Fig. 17: steady temperature about 65.4 degC in the paper
    speed: 1480 rpm
    torque: {driven1: 0 N m, driven2: 150 N m}

# A harvester-like duty cycle on the 4LZ-6A main drive (drive_4lz6a.yaml):
# one working day of idling, field work, road transport and short peaks.
# The speeds and torques are illustrative operating points of this drive,
# not measurements. Each case's `duration` is its time per cycle: belt_sim
# reports the cycle's life by Miner's rule over the cases' steady
# temperatures (docs/operating_map.md#duty-cycles, docs/model/life.md).
title: 4LZ-6A harvester duty cycle (idle, field, road, peak)
drive: drive_4lz6a.yaml
# the loss-model parameters calibrated on Tables V/VI (docs/model/calibration.md)
calibration: calibration/calibration.yaml
settings:
  losses: dynamics
  load_profile: physical
  dynamics:
    method: steady
    steady_node_spacing: 3 mm
    contact_on_wraps_only: true   # as in table4.yaml (the span tensioner -> driven2 passes inside driven1)
    initial_spin: true
    initial_loaded: true
defaults:
  tension: 120 N
  tension_meaning: slack_span
cases:
  - id: idle      # engine at idle, threshing unit unloaded
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    duration: 1 h
  - id: field     # harvesting: rated speed, threshing load
    speed: 1100 rpm
    torque: {driven1: 0 N m, driven2: 70 N m}
    duration: 6 h
  - id: road      # transport between fields: rated speed, unit idling
    speed: 1100 rpm
    torque: {driven1: 0 N m, driven2: 10 N m}
    duration: 2 h
  - id: peak      # dense crop: full speed, heavy load
    speed: 1480 rpm
    torque: {driven1: 0 N m, driven2: 120 N m}
    duration: 0.5 h

# Two cases of the 4LZ-6A with the dynamics loss source solved for the
# steady running state (method: steady), reduced thermal settings: the CLI
# end-to-end test of the main job's settings.
title: two-case table, steady dynamics
drive: drive_4lz6a.yaml
defaults:
  tension: 120 N
  tension_meaning: slack_span
settings:
  losses: dynamics
  duration: 60 s
  time_step: 2 s
  element_size: 1.0 mm
  dynamics:
    method: steady
    steady_node_spacing: 4 mm
    contact_on_wraps_only: true
cases:
  - id: 1
    speed: 300 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
  - id: 10
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 90 N m}

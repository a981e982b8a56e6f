# A 4LZ-6A case far beyond the friction capacity (900 N m on driven2 with the
# 120 N slack-span tension): the case fails in the capacity check before any
# dynamics runs.
title: overload
drive: drive_4lz6a.yaml
defaults:
  tension: 120 N
  tension_meaning: slack_span
settings:
  losses: dynamics
  duration: 30 s
  time_step: 5 s
  settle: false
  element_size: 2 mm
  dynamics:
    method: steady
    steady_node_spacing: 4 mm
    contact_on_wraps_only: true
    initial_spin: true
    initial_loaded: true
cases:
  - id: heavy
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 900 N m}

# One short case with the time-stepping dynamics on the small two-pulley
# drive (40 nodes, a few revolutions) and a short thermal run: the CLI test
# of the progress reports from inside the dynamics and thermal stages.
title: progress of a transient case
drive: ../tests/data/drive_two_pulley.yaml
settings:
  losses: dynamics
  duration: 10000 s
  time_step: 0.5 s
  settle: false
  element_size: 0.4 mm
  dynamics: {method: transient, num_nodes: 40, ramp_time: 0.1 s, max_revolutions: 6, min_revolutions: 2}
cases:
  - {id: a, speed: 300 rpm, tension: 300 N, torque: {driven: 5 N m}}

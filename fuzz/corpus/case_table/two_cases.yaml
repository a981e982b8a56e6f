# Small case table for the end-to-end tests: two of the paper's cases with
# the paper's loss values (Tables V/VI), reduced thermal settings.
title: two-case regression table
drive: drive_4lz6a.yaml
defaults:
  tension: 120 N
settings:
  losses: given
  duration: 300 s
  time_step: 2 s
  element_size: 1.0 mm
  dynamics: {num_nodes: 100}
cases:
  - id: 1
    speed: 300 rpm
    torque: {driven1: 0 N m, driven2: 0 N m}
    losses:
      external: {driving: 12.22 W, tensioner: 0.19 W, driven1: 0.38 W, idler: 7.31 W, driven2: 4.99 W}
      internal: 54.93 W
  - id: 10
    speed: 600 rpm
    torque: {driven1: 0 N m, driven2: 90 N m}
    losses:
      external: {driving: 39.26 W, tensioner: 0.16 W, driven1: 0.92 W, idler: 7.63 W, driven2: 17.53 W}
      internal: 153.50 W

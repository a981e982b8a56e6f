# Operating points of the comparison with an independent multibody code
# (docs/verification/exudyn_two_pulley.md): 600 rpm on the driving pulley,
# 300 N installed (uniform static) span tension, load torques 0, 5, 10 N m
# on the driven pulley (10 N m: tight-slack difference 119 N, 46 % of the
# capstan limit 2 T (e^(mu theta) - 1)/(e^(mu theta) + 1) = 260 N).
# Case "rest": a very slow run (6 rpm, no load) for the rest tension.
# Cases *_cd: the same with the contact damping per metre of belt of the
# Exudyn model (1e5 N s/m^2, i.e. 1766 N s/m per 17.66 mm node instead of
# 5e4 N s/m).
title: two-pulley drive, comparison with an independent multibody code
drive: drive_exudyn_two_pulley.yaml
defaults:
  tension: 300 N
  tension_meaning: installed
settings:
  losses: dynamics
  dynamics:
    method: steady
    num_nodes: 200
    steady_node_spacing: 3 mm
    ramp_time: 0.3 s
    settle_time: 0.3 s
    min_revolutions: 2
    max_revolutions: 12
    hysteresis_eta0: 0
cases:
  - {id: rest, speed: 6 rpm, torque: {driven: 0 N m}}
  - {id: m0, speed: 600 rpm, torque: {driven: 0 N m}}
  - {id: m5, speed: 600 rpm, torque: {driven: 5 N m}}
  - {id: m10, speed: 600 rpm, torque: {driven: 10 N m}}
  - {id: m0_cd, speed: 600 rpm, torque: {driven: 0 N m}, overrides: {contact: {damping: 1766 N s/m}}}
  - {id: m5_cd, speed: 600 rpm, torque: {driven: 5 N m}, overrides: {contact: {damping: 1766 N s/m}}}
  - {id: m10_cd, speed: 600 rpm, torque: {driven: 10 N m}, overrides: {contact: {damping: 1766 N s/m}}}

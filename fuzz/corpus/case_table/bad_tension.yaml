# A case whose tension the tensioner cannot reach (the belt would have to
# stretch beyond the arm's travel), between two good cases.
title: one bad case
drive: drive_4lz6a.yaml
settings: {losses: given, duration: 100 s, time_step: 5 s, element_size: 1.5 mm, settle: false}
cases:
  - id: good1
    speed: 500 rpm
    tension: 120 N
    losses: {external: {driving: 20 W}, internal: 100 W}
  - id: too_tight
    speed: 500 rpm
    tension: 60000 N
    losses: {external: {driving: 20 W}, internal: 100 W}
  - id: good2
    speed: 700 rpm
    tension: 120 N
    losses: {external: {driving: 30 W}, internal: 180 W}

# A case id that would name a folder outside --out (case_x/../../../escaped):
# refused at input, naming the place and the key cases[0].id.
title: escaping case id
drive: ../../data/drive_4lz6a.yaml
settings: {losses: given, duration: 100 s, time_step: 5 s, element_size: 1.5 mm, settle: false}
cases:
  - id: x/../../../escaped
    speed: 500 rpm
    tension: 120 N
    losses: {external: {driving: 20 W}, internal: 100 W}

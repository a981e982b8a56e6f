title: a case table whose override gives a negative radius
drive: drive_4lz6a.yaml
cases:
  - id: 1
    speed: 300 rpm
    tension: 120 N
    overrides:
      pulleys: {driven2: {pitch_diameter: -168 mm}}

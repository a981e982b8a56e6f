drive: yaml_stray/tag_comma.yaml
cases:
  - id: 1
    speed: 600 rpm
    tension: 120 N

# a case table whose list of cases ends at a stray comma
- id: 1
,

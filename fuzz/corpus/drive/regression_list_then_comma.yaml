name: x
- a
,

maps:
  a: a.yaml
scenarios:
  - {name: one, map: a, start: [0, 0], goal: [nan, 0, 0]}
  - {name: one, map: zz, start: [0, 0, 0], goal: [0, 0, 0], extra: 1}

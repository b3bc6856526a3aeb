maps: {a: a.yaml, b: "shared:nav2/b.yaml"}
scenarios:
  - {name: one, map: a, start: [0, 0, 0], goal: [1, 2, 1.5708]}
  - name: two
    map: b
    start: [-1.5, 2e1, -3.14159]
    goal: [.5, 0x10, 0]

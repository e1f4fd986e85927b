# expect: 3:18: m must be > 0, got -2.5
masses:
  - {name: a, m: -2.5}
links:
  - {name: g, between: [a, ground], k: 10}

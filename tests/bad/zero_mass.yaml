# expect: 3:18: m must be > 0, got 0
masses:
  - {name: a, m: 0}
links:
  - {name: g, between: [a, ground], k: 10}

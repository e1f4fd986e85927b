# expect: 5:47: c must be >= 0, got -1
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, ground], k: 10, c: -1}

# expect: 5:40: k must be >= 0, got -10
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, ground], k: -10}

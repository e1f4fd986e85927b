# expect: 5:40: k must be a finite number, got '1e400'
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, ground], k: 1e400}

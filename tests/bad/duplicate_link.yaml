# expect: 6:12: duplicate link name 'g'
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, ground], k: 10}
  - {name: g, between: [a, ground], k: 20}

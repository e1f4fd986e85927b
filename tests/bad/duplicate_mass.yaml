# expect: 4:12: duplicate mass name 'a' (first defined at duplicate_mass.yaml:3:5)
masses:
  - {name: a, m: 1}
  - {name: a, m: 2}
links:
  - {name: g, between: [a, ground], k: 10}

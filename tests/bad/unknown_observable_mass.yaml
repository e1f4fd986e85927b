# expect: 6:35: observable 'r' refers to unknown mass 'frame'
masses:
  - {name: seat, m: 1}
links:
  - {name: g, between: [seat, ground], k: 10}
observables: {r: {num: seat, den: frame}}

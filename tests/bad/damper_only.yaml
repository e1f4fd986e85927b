# expect: 3:5: mass 'a' has no path of links with k > 0 to ground
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, ground], c: 10}

# expect: 3:5: mass 'a' has no path of links with k > 0 to ground (stiffness matrix is singular)
masses:
  - {name: a, m: 1}
  - {name: b, m: 1}
links:
  - {name: ab, between: [a, b], k: 10}

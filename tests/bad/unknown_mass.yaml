# expect: 5:28: link 'g' joins unknown mass 'b'
masses:
  - {name: a, m: 1}
links:
  - {name: g, between: [a, b], k: 10}

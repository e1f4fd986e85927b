# expect: 4:5: link 'ab': input: rear is for links to ground
masses: [{name: a, m: 1}, {name: b, m: 1}]
links:
  - {name: ab, between: [a, b], k: 1, input: rear}
  - {name: g, between: [a, ground], k: 1}

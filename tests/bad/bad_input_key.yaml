# expect: 3:54: input must be front or rear, got 'middle'
masses: [{name: a, m: 1}]
links: [{name: g, between: [a, ground], k: 1, input: middle}]

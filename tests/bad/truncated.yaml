# expect: 4:1: did not find expected ',' or '}' while parsing a flow mapping
masses: [{name: a, m: 1},
  {name: b

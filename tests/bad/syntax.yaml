# expect: 3:1: did not find expected
masses: [{name: a, m: 1}
links: []

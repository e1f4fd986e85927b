# expect: 3:9: a link must be a mapping, got a list
masses: [{name: a, m: 1}]
links: [[a, ground, 100]]

# expect: 3:8: links must be a list, got a scalar
masses: [{name: a, m: 1}]
links: spring

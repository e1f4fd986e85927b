# expect: 3:1: duplicate key 'masses' in model
masses: [{name: a, m: 1}]
masses: [{name: b, m: 1}]

# expect: 2:17: invalid mass name 'körper'
masses: [{name: körper, m: 1}]

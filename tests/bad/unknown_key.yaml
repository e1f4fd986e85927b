# expect: 3:1: unknown key 'mass' in model (expected description, include, ground, masses, links, observables, group, drive)
masses: [{name: a, m: 1}]
mass: []

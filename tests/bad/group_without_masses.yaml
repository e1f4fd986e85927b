# expect: group 'wheels' has no masses
masses: [{name: a, m: 1}]
links: [{name: g, between: [a, ground], k: 1, group: wheels}]

# expect: 2:9: masses must be a list, got a mapping
masses: {a: 1}

# expect: 2:1: a model must be a mapping, got a scalar
just some text

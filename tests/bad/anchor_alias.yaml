# expect: 2:14: a mass must be a mapping, got a scalar
description: &x text
masses: [*x]

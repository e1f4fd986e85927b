# expect: 3:18: m must be a finite number, got '.nan'
masses:
  - {name: a, m: .nan}

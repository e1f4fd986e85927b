# expect: 3:5: mass has no 'name'
masses:
  - {m: 3}

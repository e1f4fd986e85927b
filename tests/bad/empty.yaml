# expect: empty model file


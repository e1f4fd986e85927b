# expect: 2:10: include: nothere.yaml: cannot open: No such file or directory
include: nothere.yaml

# expect: 2:10: includes nested deeper than 16 (a cycle?)
include: include_cycle.yaml

# params/foam.yaml (the 11-DOF model of Weerapong et al. 2023 with its foam
# cushion) on the wheelchair of params/wheelchair/manual_contact.yaml, whose
# tyres can leave the ground and have a radius: for kerb descents and
# surfaces (wcfit transient --surface ...).  In the frequency domain it is
# params/foam.yaml.
description: 11-DOF wheelchair-occupant model, foam cushion, tyres that can leave the ground
include: [occupant/patil.yaml, wheelchair/manual_contact.yaml]
links:
  - {name: cushion, between: [seat, frame], k: 183200, c: 1689}  # k8a, c8a
observables:
  seat_transmissibility: {num: seat, den: frame}

# tests/surfaces.sh: params/foam_contact.yaml with a cushion that bottoms
# out: a stop 0.5 mm beyond its static compression, of 2e6 N/m.  The gap and
# the stop's stiffness are an illustration, not a measured cushion.
description: foam_contact with a cushion stop (test)
include: [../../params/occupant/patil.yaml, ../../params/wheelchair/manual_contact.yaml]
links:
  - {name: cushion, between: [seat, frame], k: 183200, c: 1689, stop: {gap: 0.0005, k: 2e6}}
observables:
  seat_transmissibility: {num: seat, den: frame}

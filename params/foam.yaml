# Occupant on a manual wheelchair with a Comfort Mate foam cushion: the
# 11-DOF model of Weerapong et al. 2023 (IJICIC 19(6):1933-1950).
# Cushion k8a, c8a: Table 2 (from Garcia-Mendez et al. 2012, their ref. [8]).
description: 11-DOF wheelchair-occupant model, Comfort Mate foam cushion
include: [occupant/patil.yaml, wheelchair/manual.yaml]
links:
  - {name: cushion, between: [seat, frame], k: 183200, c: 1689}  # k8a, c8a
observables:
  # cushion transmissibility as measured: seat (cushion top) over frame
  seat_transmissibility: {num: seat, den: frame}

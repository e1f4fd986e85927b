# Manual wheelchair without its cushion: seat, frame (suspension), front and
# rear tires.  Source: Weerapong et al. 2023, Table 2 (their refs. [8, 21]).
# The cushion (seat - frame link) is a separate file, e.g. params/foam.yaml.
# input: rear marks the rear wheels' contact: with --wheelbase L a command
# delays their input by L / speed behind the front casters'.
# Table 2 gives y0 = 5.0 mm (the text says 0.005 mm); transmissibility does
# not depend on it (the model is linear).
description: manual wheelchair, Table 2 of Weerapong et al. 2023, no cushion
ground: {amplitude: 0.005}   # y0, m
masses:
  - {name: seat,       m: 1.5}   # m8
  - {name: frame,      m: 15}    # m9 ("suspension")
  - {name: front_tire, m: 1.0}   # m10
  - {name: rear_tire,  m: 1.6}   # m11
links:
  - {name: frame_front_tire,  between: [frame, front_tire],  k: 13400, c: 700}  # k9f, c9f
  - {name: frame_rear_tire,   between: [frame, rear_tire],   k: 74600, c: 700}  # k9r, c9r
  - {name: front_tire_ground, between: [front_tire, ground], k: 60000, c: 500}  # k10, c10
  - {name: rear_tire_ground,  between: [rear_tire, ground],  k: 6000,  c: 500, input: rear}  # k11, c11 (as printed)

# Manual wheelchair of params/wheelchair/manual.yaml (Weerapong et al. 2023,
# Table 2: the same masses, springs and dampers) whose tyres can leave the
# ground: each tyre link is unilateral (it pushes, never pulls) and has a
# wheel radius, so that a time response (wcfit transient) follows kerbs,
# gaps and slats as a wheel does.  The paper gives no wheel sizes: the radii
# are those of a 5 in caster and a 24 in rear wheel, sizes common on manual
# chairs, not measured on the paper's chair: set your chair's.  Give the
# wheelbase (front caster to rear axle) with --wheelbase.
# The frequency-domain commands linearise this model about full contact:
# they give the numbers of manual.yaml.
description: manual wheelchair of Weerapong et al. 2023, tyres that can leave the ground
ground: {amplitude: 0.005}   # y0, m
masses:
  - {name: seat,       m: 1.5}   # m8
  - {name: frame,      m: 15}    # m9 ("suspension")
  - {name: front_tire, m: 1.0}   # m10
  - {name: rear_tire,  m: 1.6}   # m11
links:
  - {name: frame_front_tire,  between: [frame, front_tire],  k: 13400, c: 700}  # k9f, c9f
  - {name: frame_rear_tire,   between: [frame, rear_tire],   k: 74600, c: 700}  # k9r, c9r
  - {name: front_tire_ground, between: [front_tire, ground], k: 60000, c: 500,
     contact: unilateral, radius: 0.0635}               # k10, c10; 5 in caster
  - {name: rear_tire_ground,  between: [rear_tire, ground],  k: 6000,  c: 500,
     input: rear, contact: unilateral, radius: 0.3048}  # k11, c11; 24 in wheel

# The occupant of params/occupant/patil.yaml on a rigid seat: the same
# masses and links (Weerapong et al. 2023, IJICIC 19(6):1933-1950, Table
# 1), with pelvis_seat ending at the ground instead of the seat plate.
# tests/drive.sh checks that params/foam.yaml with --drive seat (the seat's
# motion prescribed) is this model, in every command that takes --drive.
description: occupant on a rigid seat (test reference for --drive seat)
group: occupant
masses:
  - {name: head,      m: 5.5}
  - {name: back,      m: 6.94}
  - {name: torso,     m: 33.33}
  - {name: thorax,    m: 1.38}
  - {name: diaphragm, m: 0.46}
  - {name: abdomen,   m: 6.02}
  - {name: pelvis,    m: 27.7}
links:
  - {name: head_back,         between: [head, back],         k: 53640, c: 3651}
  - {name: back_torso,        between: [back, torso],        k: 53640, c: 3651}
  - {name: back_pelvis,       between: [back, pelvis],       k: 53640, c: 3651}
  - {name: torso_thorax,      between: [torso, thorax],      k: 894.1, c: 298}
  - {name: thorax_diaphragm,  between: [thorax, diaphragm],  k: 894.1, c: 298}
  - {name: diaphragm_abdomen, between: [diaphragm, abdomen], k: 894.1, c: 298}
  - {name: abdomen_pelvis,    between: [abdomen, pelvis],    k: 894.1, c: 298}
  - {name: pelvis_seat,       between: [pelvis, ground],     k: 25500, c: 378}
ground: {amplitude: 0.005}

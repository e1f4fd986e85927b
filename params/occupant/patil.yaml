# Seated occupant, 7 masses (head ... pelvis) and their tissue links.
# Source: Weerapong et al. 2023, IJICIC 19(6):1933-1950, Table 1 (values of
# Liang & Chiang's occupant model, their ref. [16]); link topology as
# corrected in doc/model.md (eqs. 4 and 9 typos: k2 joins back
# and pelvis, k7 joins pelvis and seat).  Table 1's "(N)" for springs is N/m.
# pelvis_seat refers to the mass 'seat' defined by the wheelchair file.
# group: occupant gives the paths occupant.body_mass (kg, 81.33 here) and
# occupant.scale_tissue (0/1): setting the body mass scales these masses
# together, and with scale_tissue 1 these links' k and c too.
description: seated occupant, Table 1 of Weerapong et al. 2023
group: occupant
masses:
  - {name: head,      m: 5.5}    # m1
  - {name: back,      m: 6.94}   # m2
  - {name: torso,     m: 33.33}  # m3
  - {name: thorax,    m: 1.38}   # m4
  - {name: diaphragm, m: 0.46}   # m5
  - {name: abdomen,   m: 6.02}   # m6
  - {name: pelvis,    m: 27.7}   # m7
links:
  - {name: head_back,         between: [head, back],         k: 53640, c: 3651}  # k1, c1
  - {name: back_torso,        between: [back, torso],        k: 53640, c: 3651}  # k32, c32
  - {name: back_pelvis,       between: [back, pelvis],       k: 53640, c: 3651}  # k2, c2
  - {name: torso_thorax,      between: [torso, thorax],      k: 894.1, c: 298}   # k3, c3
  - {name: thorax_diaphragm,  between: [thorax, diaphragm],  k: 894.1, c: 298}   # k4, c4
  - {name: diaphragm_abdomen, between: [diaphragm, abdomen], k: 894.1, c: 298}   # k5, c5
  - {name: abdomen_pelvis,    between: [abdomen, pelvis],    k: 894.1, c: 298}   # k6, c6
  - {name: pelvis_seat,       between: [pelvis, seat],       k: 25500, c: 378}   # k7, c7

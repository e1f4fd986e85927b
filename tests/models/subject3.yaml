# A synthetic 3-DOF subject (an upper body on the seated pelvis, the cushion,
# the frame on its tyres): numbers chosen for tests/lackfit.sh, not measured.
# Its seat/frame transmissibility peaks at 1.33 near 3.7 Hz; the paper's
# 11-DOF model fitted to it with only the cushion free cannot describe it.
description: a 3-DOF subject on a cushion on a wheelchair frame (synthetic, for the lack-of-fit test)
masses:
  - {name: body, m: 55}
  - {name: seat, m: 4}
  - {name: frame, m: 16}
links:
  - {name: body_seat, between: [body, seat], k: 45000, c: 1200}
  - {name: cushion, between: [seat, frame], k: 150000, c: 900}
  - {name: tyres, between: [frame, ground], k: 250000, c: 400}
observables:
  seat_transmissibility: {num: seat, den: frame}

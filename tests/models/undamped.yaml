# undamped: Z(w) is singular at 1 Hz when k = (2 pi)^2 N/m (m = 1 kg)
masses: [{name: a, m: 1}]
links: [{name: g, between: [a, ground], k: 10}]
observables: {t: {num: a}}

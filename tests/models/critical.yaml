# One mass, critically damped (c = 2 sqrt(k m)): the two complex modes
# coincide (a defective eigenvalue -10 1/s), so modal superposition must
# refuse with exit 1 while the direct method works.
masses: [{name: a, m: 1}]
links: [{name: s, between: [a, ground], k: 100, c: 20}]

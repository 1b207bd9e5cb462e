# Extended chained form 1 + 3 + 2 (generator, chains of length 3 and 2).
name: multichain
states: [x1, a1, a2, a3, b1, b2]
inputs: [u1, u2, u3]
dynamics: {x1: u1, a1: u2, a2: a1*u1, a3: a2*u1, b1: u3, b2: b1*u1}
chained_form: {coordinates: [x1, a1, a2, a3, b1, b2]}

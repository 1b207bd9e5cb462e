# First-order chained form, n = 3 (stabilizers note 7.2 reference rows).
name: chained_n3
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1}
chained_form: {coordinates: [x1, x2, x3]}

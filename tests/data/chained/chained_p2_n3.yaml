# Second-order chained form, n = 3: y1'' = u1, y2'' = u2, y3'' = y2 u1.
name: chained_p2_n3
order: 2
states: [y1, y2, y3]
inputs: [u1, u2]
dynamics: {y1: u1, y2: u2, y3: y2*u1}
chained_form: {coordinates: [y1, y2, y3]}

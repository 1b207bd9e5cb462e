# n = 4 chained form with the matched disturbance of the stabilizers note 5.7:
# d = (0.15 + 0.1 sin 2t, -0.2 + 0.3 cos 3t) on the chained inputs.
name: chained_n4_matched
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
perturbations:
  - {input: v1, expr: 0.15 + 0.1*sin(2*t), bound: 0.25}
  - {input: v2, expr: -0.2 + 0.3*cos(3*t), bound: 0.5}

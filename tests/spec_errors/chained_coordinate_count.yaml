# expect: 7:16: error: chained_form.coordinates: expected 3 coordinates (one per state), got 2
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics: {x: u1, y: theta*u1, theta: u2}
chained_form:
  coordinates: [x, y]

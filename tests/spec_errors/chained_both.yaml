# expect: 7:3: error: chained_form: give either 'generator' and 'chains', or 'coordinates', not both
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
chained_form:
  generator: x
  chains: [y]
  coordinates: [x, y]

# expect: 3:10: error: states[0]: 't' is reserved (time, pi or a function name) and cannot be declared
name: car
states: [t, y]
inputs: [u1, u2]
dynamics: {t: u1, y: u2}

# expect: 5:1: error: dynamic: unknown key 'dynamic' (expected one of: name, title, order, states, inputs, parameters, dynamics, domain, constraints, chained_form, perturbations, controller, simulation, limits, reference, report)
name: car
states: [x, y]
inputs: [u1, u2]
dynamic:
  x: u1
  y: u2

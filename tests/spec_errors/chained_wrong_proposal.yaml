# expect: 12:3: error: chained_form: the coordinates do not give the canonical chained form: z3' - z2*v1 = -(cos(theta)^3 - 1)*sec(theta)^2*tan(phi)*u1/l (expected 0; 3 chained inputs needed, the system has 2)
name: four_wheel_car
states: [x, y, theta, phi]
inputs: [u1, u2]
parameters: {l: 1.0}
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: tan(phi)/l*u1
  phi: u2
chained_form:
  coordinates: [x, tan(phi)/l, tan(theta), y]

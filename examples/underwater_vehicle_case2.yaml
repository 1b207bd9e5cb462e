# Underwater vehicle (thesis (4.28)) with the case-2 model-level perturbation
# (sec. 4.4.2, 4.4.4.2, eq. (4.35), (4.36); simulation sec. 4.4.6.2).
# Same model, domain and chained coordinates (4.31) as underwater_vehicle.yaml.
# Matched perturbation in the chained inputs, p_i = regressor_i * theta_i:
#   p1 = z1 phi1 th1 on v1, p2 = z2 phi2 th2 on v2, p3 = z4 phi3 th3 on v3,
#   p4 = z6 phi4 th4 on v4, with (sec. 4.4.6.2, x_i = z_i)
#   phi1 = 0.5 sin(x1) + 0.3 sin(2 x2), phi2 = x1 + t x3,
#   phi3 = 0.2 cos(x5) + 0.5 sin(x4),   phi4 = x5 + x4 x5 + t x6.
# True values: (th1..th4) = (-4, -2, 4, 3), those of Fig. 4.10 with initial
# condition (i). Fig. 4.11 uses (4, -3, -2, 1) with initial condition (ii); a
# spec has one theta per entry, so (ii) is run here with the Fig. 4.10 values.
# Since p1 enters v1, it also reaches z3' = z2 (v1 + p1) and z5' = z4 (v1 + p1),
# as in (4.36). (The thesis' (4.42)-(4.45) print x3 / x2 x1 in the z5 line;
# that is a misprint of (4.36).)
name: underwater_vehicle_case2
title: Underwater vehicle, kinematic model, model-level perturbation (case 2)
order: 1
states: [x, y, z, phi, theta, psi]
inputs: [u1, u2, u3, u4]
dynamics:
  x: cos(psi)*cos(theta)*u1
  y: sin(psi)*cos(theta)*u1
  z: -sin(theta)*u1
  phi: u2 + sin(phi)*tan(theta)*u3 + cos(phi)*tan(theta)*u4
  theta: cos(phi)*u3 - sin(phi)*u4
  psi: sin(phi)*sec(theta)*u3 + cos(phi)*sec(theta)*u4
domain:
  phi: [-pi/2, pi/2]
  theta: [-pi/2, pi/2]
  psi: [-pi/2, pi/2]
chained_form:
  coordinates: [x, tan(psi), y, -tan(theta)*sec(psi), z, phi]
perturbations:
  - input: v1
    regressor: z1*(0.5*sin(z1) + 0.3*sin(2*z2))
    theta: -4
  - input: v2
    regressor: z2*(z1 + t*z3)
    theta: -2
  - input: v3
    regressor: z4*(0.2*cos(z5) + 0.5*sin(z4))
    theta: 4
  - input: v4
    regressor: z6*(z5 + z4*z5 + t*z6)
    theta: 3
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [0, 1, -1, pi/5, pi/8, pi/6]
    - [1, -1, 1, pi/6, pi/10, pi/8]
  success_radius: 1e-2

# Planar PPR manipulator driven by end-effector forces, reduced to (5.33)
# (thesis sec. 5.3.5, eq. (5.25)-(5.35)); chained form (5.34), (5.35).
# Inputs u1, u2 are the thesis' v1 = q2'', v2 = q3'' of (5.33) (renamed: the
# tool names chained inputs v*).
# a5 = (a4 - a2 l3)/(a4 - a1 l3), a6 = (a4 l3 - a3)/(a4 - a1 l3) with
# a1 = m1+m2+m3, a2 = m2+m3, a3 = I3 + m3 d3^2, a4 = m3 d3 and Table 5.2
# (m1 = m2 = 0.5, m3 = 1, I3 = 1, d3 = 1, l3 = 2): a1 = 2, a2 = 1.5, a3 = 2,
# a4 = 1, so a5 = 2/3 and a6 = 0 (a4 l3 = a3). With these values the q3''
# coupling vanishes and (5.34) reduces to y1 = q2, y3 = q1; a5, a6 stay
# symbolic in the analysis. (5.32) was re-derived from (5.26)-(5.28): correct.
# Coordinates (5.34) as printed. Domain |q3| < pi/2 (tan, sec).
# Initial conditions (q, q') of Figs. 5.5, 5.6 (the text calls them 6.6, 6.7).
name: ppr_planar
title: Planar PPR manipulator with end-effector forces (second order)
order: 2
states: [q1, q2, q3]
inputs: [u1, u2]
parameters: {a5: 0.66666666666666667, a6: 0.0}
dynamics:
  q1: a5*tan(q3)*u1 + a6*sec(q3)*u2
  q2: u1
  q3: u2
domain:
  q3: [-pi/2, pi/2]
chained_form:
  coordinates: [q2 - a6/a5*(cos(q3) - 1), a5*tan(q3), q1 - a6*sin(q3)]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [-0.5, 1, pi/8, 0, 0, 0]
    - [0.93, 5.43, -0.4*pi, 0, 2.5, 0]
  success_radius: 1e-2

# expect: 12:10: `theta_dot` is not a state; `zero` lists states whose derivative vanishes
# hint: coordinates and momenta: did you mean `p_theta`?
mechc: 1
name: pendulum_hamiltonian
parameters: {m: 1.0, l: 1.0, g: 9.81}
coordinates:
  theta: {initial: 0.5, unit: rad}
hamiltonian:
  momenta: {theta: 0.0}
  H: p_theta**2/(2*m*l**2) + m*g*l*(1 - cos(theta))
trim:
  zero: [theta_dot]
  free: [theta]
simulate: {duration: 1.0, dt: 0.01}

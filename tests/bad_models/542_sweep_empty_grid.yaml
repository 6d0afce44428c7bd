# expect: 20:30: the grid is empty (n = 0)
# stage: validate
mechc: 1
name: pendulum_sweep
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
simulate:
  duration: 10.0
  dt: 0.01
  integrator: rk4
sweep:
  product:
    l: {linspace: [0.5, 2.0, 0]}

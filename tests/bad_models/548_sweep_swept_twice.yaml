# expect: 21:11: `l` is swept twice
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
    l: [1.0, 2.0]
    zip: {l: [3.0]}

# expect: 22:5: `theta_dt` is not a parameter, coordinate or rate of the model
# stage: validate
# hint: did you mean `theta_dot`?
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
  seed: 1
  product:
    theta_dt: {linspace: [0.5, 2.0, 10]}

# expect: 22:7: `duration`/`dt` = 10/9.99989e-321 = inf output intervals, too many to store
# hint: `dt` is the interval between logged samples: use a larger `dt` or a shorter `duration`
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot
outputs:
  bob_x: l*sin(theta)
simulate:
  duration: 10.0
  integrator: rk4
  dt: 1.0e-320

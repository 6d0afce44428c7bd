# expect: 18:16: the initial state violates the constraint `rod`: f = 0.5 (tolerance 1e-08)
# hint: let mechc project them with `simulate: {project_initial: true}` or `--project-initial`
# stage: derive
mechc: 1
name: cart_pendulum
parameters:
  m: 1.0
  l: 1.0
  g: 9.81
coordinates:
  x: 0.479425538604203
  y: 0.8775825618903728
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2)
  potential: -m*g*y
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - 0.5*l
simulate:
  duration: 1.0
  dt: 0.01

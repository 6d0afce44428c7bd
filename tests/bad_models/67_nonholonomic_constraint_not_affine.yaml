# expect: 18:19: the nonholonomic constraint `rod` is not affine in the rates: ∂g/∂x_dot depends on `x_dot`
# hint: each rate may appear only to the first power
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
    nonholonomic: x*x_dot**2 + y*y_dot
simulate:
  duration: 1.0
  dt: 0.01

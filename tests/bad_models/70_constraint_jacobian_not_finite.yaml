# expect: 18:16: the Jacobian G of the constraint `rod` is not finite at the initial state
# hint: check the initial values of the coordinates and the parameters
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
    holonomic: sqrt(x**2 + y**2) - l + log(x - 0.479425538604203)
simulate:
  duration: 1.0
  dt: 0.01

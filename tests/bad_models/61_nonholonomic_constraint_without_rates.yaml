# expect: 17:19: the nonholonomic constraint `rod` uses no rates
# hint: a constraint f(t, q) = 0 on the coordinates alone is written `holonomic:`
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
    nonholonomic: sqrt(x**2 + y**2) - l
simulate:
  duration: 1.0
  dt: 0.01

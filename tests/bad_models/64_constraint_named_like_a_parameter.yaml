# expect: 16:11: `m` is declared twice: as a constraint and as a parameter on line 6
# hint: rename the constraint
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
  - name: m
    holonomic: sqrt(x**2 + y**2) - l
simulate:
  duration: 1.0
  dt: 0.01

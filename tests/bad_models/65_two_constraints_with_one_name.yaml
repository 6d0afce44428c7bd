# expect: 18:11: two constraints are named `rod` (the first is number 1)
# hint: give each constraint its own `name`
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
    holonomic: sqrt(x**2 + y**2) - l
  - name: rod
    holonomic: x**2 + y**2 - l**2
simulate:
  duration: 1.0
  dt: 0.01

# expect: 18:5: constraint `rod` gives both `holonomic` and `nonholonomic`
# hint: split it into two named constraints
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
    nonholonomic: x*x_dot + y*y_dot
simulate:
  duration: 1.0
  dt: 0.01

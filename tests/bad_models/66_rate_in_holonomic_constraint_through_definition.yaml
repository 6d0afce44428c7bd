# expect: 19:40: the holonomic constraint `rod` uses the rate `x_dot` through `stretch`
# hint: f(t, q) = 0 may not use rates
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
definitions:
  stretch: x_dot*0.1
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l + stretch
simulate:
  duration: 1.0
  dt: 0.01

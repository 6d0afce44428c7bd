# expect: 20:16: the constraint `rod_again` is redundant at the initial state: its row of G is a combination of those of `rod`
# hint: remove it (dependent constraints leave their forces λ undetermined)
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
    holonomic: sqrt(x**2 + y**2) - l
  - name: rod_again
    holonomic: x**2 + y**2 - l**2
simulate:
  duration: 1.0
  dt: 0.01

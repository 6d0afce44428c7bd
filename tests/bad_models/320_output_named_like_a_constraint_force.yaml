# expect: 18:11: constraint `rod` logs its force as `lambda_rod`, which is declared as an output on line 16
# hint: rename the constraint or the output `lambda_rod`
mechc: 1
name: cartesian_pendulum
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
outputs:
  lambda_rod: -m*g*y/l
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l
simulate:
  duration: 1.0
  dt: 0.01

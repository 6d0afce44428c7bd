# expect: 17:3: 2 free variables for 4 equations (2 zeroed derivatives and 2 constraint rows); it must be square
# hint: free 2 more of `x_dot`, `y_dot`, `m`, `l`, `g`
mechc: 1
name: pendulum_cartesian
parameters: {m: 1.0, l: 1.0, g: 9.81}
coordinates:
  x: {initial: 0.479425538604203, rate: 0.0, unit: m}
  y: {initial: 0.8775825618903728, rate: 0.0, unit: m}
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2)
  potential: -m*g*y
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l
simulate: {duration: 1.0, dt: 0.01}
trim:
  free: [x, y]

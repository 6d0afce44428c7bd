# expect: 8:19: the `x` grid is not strictly increasing: 0.1 after 0.2
# hint: sort the rows by the grid and remove repeated points
mechc: 1
name: lift
coordinates: {alpha: 0.0}
tables:
  cl:
    x: [0.0, 0.2, 0.1, 0.3]
    values: [0.0, 1.0, 0.5, 1.2]
    input: alpha
    outside: clamp
lagrangian: {kinetic: 0.5*alpha_dot**2}
forces: {alpha: -cl}
simulate: {duration: 1.0, dt: 0.01}

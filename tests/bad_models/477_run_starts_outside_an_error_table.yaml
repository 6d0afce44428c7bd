# expect: 11:12: the run starts outside table `cl`: its input `alpha` is not in [0, 0.2] at t = 0
# hint: start inside the table's grid, extend the grid, or declare `outside: clamp` or `extrapolate`
# stage: derive
mechc: 1
name: lift
coordinates: {alpha: 0.5}
tables:
  cl:
    x: [0.0, 0.1, 0.2]
    values: [0.0, 0.5, 0.6]
    input: alpha
    outside: error
lagrangian: {kinetic: 0.5*alpha_dot**2}
forces: {alpha: -cl}
simulate: {duration: 1.0, dt: 0.01}

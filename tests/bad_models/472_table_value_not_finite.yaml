# expect: 9:24: the table value `nan` is not finite
# hint: a table holds finite numbers only
mechc: 1
name: lift
coordinates: {alpha: 0.0}
tables:
  cl:
    x: [0.0, 0.1, 0.2]
    values: [0.0, 0.5, .nan]
    input: alpha
    outside: clamp
lagrangian: {kinetic: 0.5*alpha_dot**2}
forces: {alpha: -cl}
simulate: {duration: 1.0, dt: 0.01}

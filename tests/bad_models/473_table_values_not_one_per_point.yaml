# expect: 9:13: `values` needs one entry per x (3), got 2
# hint: give one value (1-D) or one row (2-D) for each point of `x`
mechc: 1
name: lift
coordinates: {alpha: 0.0}
tables:
  cl:
    x: [0.0, 0.1, 0.2]
    values: [0.0, 0.5]
    input: alpha
    outside: clamp
lagrangian: {kinetic: 0.5*alpha_dot**2}
forces: {alpha: -cl}
simulate: {duration: 1.0, dt: 0.01}

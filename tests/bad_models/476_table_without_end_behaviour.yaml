# expect: 7:3: missing required field `outside` in table `cl`
# hint: declare what the table gives beyond its grid
mechc: 1
name: lift
coordinates: {alpha: 0.0}
tables:
  cl:
    x: [0.0, 0.1, 0.2]
    values: [0.0, 0.5, 0.6]
    input: alpha
lagrangian: {kinetic: 0.5*alpha_dot**2}
forces: {alpha: -cl}
simulate: {duration: 1.0, dt: 0.01}

# expect: 15:3: output `y_F` takes the name of a logged quantity: `y_F` is the output y of the port input `F` (eq. 4.173)
# hint: rename the output, e.g. `y_F_output`
mechc: 1
name: output_named_port_output
parameters: {m: 1.0, k: 4.0}
inputs:
  F: 0.0
port_hamiltonian:
  states: {q: 0.1, p: 0.0}
  H: p**2/(2*m) + k*q**2/2
  J: [[0, 1], [-1, 0]]
  g: [[0], [1]]
  inputs: [F]
outputs:
  y_F: p/m
simulate: {duration: 1.0, dt: 0.1}

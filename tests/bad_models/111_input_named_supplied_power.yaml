# expect: 7:3: input `supplied_power` takes the name of a logged quantity: `supplied_power` is the supplied power
# hint: rename the input, e.g. `supplied_power_input`
mechc: 1
name: input_named_supplied_power
parameters: {m: 1.0, k: 4.0}
inputs:
  supplied_power: 0.0
port_hamiltonian:
  states: {q: 0.1, p: 0.0}
  H: p**2/(2*m) + k*q**2/2
  J: [[0, 1], [-1, 0]]
  g: [[0], [1]]
  inputs: [supplied_power]
simulate: {duration: 1.0, dt: 0.1}

# expect: 6:20: state `H` takes the name of a logged quantity: `H` is the Hamiltonian H
# hint: rename the state, e.g. `H_state`
mechc: 1
name: state_named_hamiltonian
port_hamiltonian:
  states: {q: 0.1, H: 0.0}
  H: H**2/2 + q**2/2
  J: [[0, 1], [-1, 0]]
simulate: {duration: 1.0, dt: 0.1}

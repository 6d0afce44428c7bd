# expect: 9:1: constraints work with Lagrangian models only; they cannot be combined with a `port_hamiltonian` model
# hint: eliminate the constraints with independent coordinates
mechc: 1
name: constraints_with_port_hamiltonian
port_hamiltonian:
  states: {q: 0.1, p: 0.0}
  H: p**2/2 + q**2/2
  J: [[0, 1], [-1, 0]]
constraints:
  - name: fixed
    holonomic: q - 0.1
simulate: {duration: 1.0, dt: 0.1}

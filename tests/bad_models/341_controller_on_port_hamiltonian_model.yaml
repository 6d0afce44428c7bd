# expect: 12:1: IDA-PBC here is for the mechanical form (4.190)
# hint: write the plant with coordinates and `hamiltonian: H:`
mechc: 1
name: controller_on_port_hamiltonian_model
parameters:
  m: 1.0
  k: 2.0
port_hamiltonian:
  states: {q: 0.1, p: 0.0}
  H: p**2/(2*m) + k/2*q**2
  J: [[0, 1], [-1, 0]]
controller:
  ida_pbc:
    G: [[0], [1]]
    controls: [u]
    V_d: q**2
    equilibrium: {q: 0}
simulate: {duration: 1.0, dt: 0.1}

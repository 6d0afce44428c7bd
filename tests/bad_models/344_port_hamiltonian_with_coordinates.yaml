# expect: 5:1: a port-Hamiltonian model has `states`, not `coordinates`
# hint: move the coordinates into `port_hamiltonian: states:`
mechc: 1
name: port_hamiltonian_with_coordinates
coordinates:
  x: 0.1
port_hamiltonian:
  states: {q: 0.1, p: 0.0}
  H: p**2/2 + q**2/2
  J: [[0, 1], [-1, 0]]
simulate: {duration: 1.0, dt: 0.1}

# expect: 12:1: constraints work with Lagrangian models only; they cannot be combined with a `hamiltonian` model
# hint: eliminate the constraints with independent coordinates
mechc: 1
name: constraints_with_hamiltonian
parameters:
  l: 1.0
coordinates:
  x: 0.6
  y: 0.8
hamiltonian:
  H: (p_x**2 + p_y**2)/2 - 9.81*y
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l
simulate: {duration: 1.0, dt: 0.1}

# expect: 17:1: constraints work with Lagrangian models only
# hint: eliminate the constraints with independent coordinates
mechc: 1
name: constraints_with_hamiltonian_formulation
formulation: hamiltonian
parameters:
  m: 1.0
  l: 1.0
  g: 9.81
coordinates:
  x: {initial: 0.6}
  y: {initial: 0.8}
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2)
  potential: -m*g*y
simulate: {duration: 1.0, dt: 0.01}
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l

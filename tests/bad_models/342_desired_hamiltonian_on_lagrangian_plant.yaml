# expect: 16:5: `H_d` needs a `hamiltonian` plant; a `lagrangian` plant takes `V_d`
# hint: write `V_d:`
mechc: 1
name: desired_hamiltonian_on_lagrangian_plant
parameters:
  m: 1.0
  k: 2.0
coordinates:
  x: 0.1
lagrangian:
  kinetic: 0.5*m*x_dot**2
controller:
  ida_pbc:
    G: [[1]]
    controls: [u]
    H_d: 0.5*m*x_dot**2 + k/2*x**2
    equilibrium: {x: 0}
simulate: {duration: 1.0, dt: 0.1}

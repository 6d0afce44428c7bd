# expect: 13:1: constraints work with Lagrangian models only; they cannot be combined with a `controller`
# hint: eliminate the constraints with independent coordinates
mechc: 1
name: constraints_with_controller
parameters:
  m: 1.0
  K: 4.0
coordinates:
  x: 0.1
  y: 0.1
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2)
constraints:
  - name: diagonal
    holonomic: x - y
controller:
  ida_pbc:
    G: [[1], [1]]
    controls: [u]
    V_d: K/2*(x**2 + y**2)
    equilibrium: {x: 0, y: 0}
simulate: {duration: 1.0, dt: 0.1}

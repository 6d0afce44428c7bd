# expect: 9:3: output `E` takes the name of a logged quantity: `E` is the energy E = T + V
# hint: rename the output, e.g. `E_output`; mechc writes its own column `E`
mechc: 1
name: output_named_energy
parameters: {m: 1.0, k: 4.0}
coordinates: {x: {initial: 0.1, rate: 0.0}}
lagrangian: {kinetic: m*x_dot**2/2, potential: k*x**2/2}
outputs:
  E: m*x_dot**2/2 + k*x**2/2
simulate: {duration: 1.0, dt: 0.1}

# expect: 15:17: the inertia of `block` about its centre of mass is not positive semi-definite: its principal moments are -1, 1.5, 3
# hint: `products` are [Ixy, Ixz, Iyz] = [∫ xy dm, ...], enter the matrix negated, and are bounded by the moments
mechc: 1
name: block_with_large_products
description: Moments that are fine alone, with a product of inertia Ixy larger than they allow.
parameters: {m: 1.0}
coordinates: {q: 0.0}
bodies:
  block:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    inertia:
      about: centre_of_mass
      moments: [1, 1, 1.5]
      products: [2, 0, 0]
simulate: {duration: 1.0, dt: 0.01}

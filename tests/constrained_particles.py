"""Point masses in 3D under gravity with holonomic constraints, written as model files: projections of any
number of rows (``tests/test_unrolled_projection.py``, ``test_kept_cfunc.py``, ``test_native_kernels.py``)."""

from __future__ import annotations

PARTICLES = """mechc: 1
name: {name}
parameters:
  m: {{value: 1.0}}
  a: {{value: 0.5}}
  g: {{value: 9.81}}
coordinates:
{coordinates}
lagrangian:
  kinetic: {kinetic}
  potential: {potential}
constraints:
{constraints}
simulate: {{duration: 1.0, dt: 0.01, project_initial: true}}
"""


def particles(path, name: str, count: int, constraints: list[str]):
    """Point masses in 3D under gravity with the given holonomic constraints (rods, planes): one position
    row and one velocity row per constraint (eq. 4.1)."""
    coordinates = "\n".join(f"  {axis}{k}: {{initial: {0.4 * k + 0.1 * j}, rate: {0.3 * j - 0.2 * k}}}"
                            for k in range(1, count + 1) for j, axis in enumerate("xyz"))  # fmt: skip
    kinetic = " + ".join(f"0.5*m*({axis}{k}_dot**2)" for k in range(1, count + 1) for axis in "xyz")
    potential = " + ".join(f"m*g*z{k}" for k in range(1, count + 1))
    rows = "\n".join(f"  - name: c{n}\n    holonomic: {text}" for n, text in enumerate(constraints))
    target = path / f"{name}.yaml"
    target.write_text(PARTICLES.format(name=name, coordinates=coordinates, kinetic=kinetic, potential=potential,
                                       constraints=rows), encoding="utf-8")  # fmt: skip
    return target


def rod(k: int, n: int) -> str:
    return f"(x{k} - x{n})**2 + (y{k} - y{n})**2 + (z{k} - z{n})**2 - a**2"


def four_rods(path):
    """Four particles, a chain of three rods and a plane: four rows of each kind, more than the unrolled
    projection writes out, so its ``project`` is the loops, a numba cfunc."""
    return particles(path, "four_rods", 4, [rod(1, 2), rod(2, 3), rod(3, 4), "z1 - 0.1*x4"])


"""h of M q̈ + h = Q for bodies by d'Alembert (kinematics/dalembert.py) against Euler–Lagrange (4.79).

The same system is derived twice: with the bodies' bias forces (the default) and with
``bias_forces=None``, which makes derive/lagrange.py differentiate L = T − V as for a
hand-written model. Both forcings must agree at random states for every body model: 3D
rotations with gyroscopic terms (spherical pendulum, free box), a tilted planar joint with
a hand-written spring in L (puck), prescribed-free chains and loads (manipulator).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import symengine as se

from mechc.derive import derive
from mechc.pipeline import load_model
from mechc.system import build_system

from .conftest import MODELS

# Two arrangements of the same expressions evaluated in float64: rounding only (~1e-15
# relative per operation over a few hundred operations), on forces of order 1–100.
SAME_FORCING = 1e-10
MODELS_WITH_BODIES = ["planar_manipulator", "double_pendulum_bodies", "spherical_pendulum", "rigid_rod_pendulum",
                      "free_rigid_body", "puck_on_incline"]  # fmt: skip


@pytest.mark.parametrize("name", MODELS_WITH_BODIES)
def test_dalembert_forcing_equals_euler_lagrange(name):
    model = load_model(MODELS / f"{name}.yaml")
    system = build_system(model)
    assert system.bias_forces is not None
    fast, lagrange = derive(system), derive(replace(system, bias_forces=None))
    symbols = list(system.coordinates) + list(system.rates) + list(system.parameters) + [system.time]
    values = {str(p): model.parameters[str(p)].value for p in system.parameters}
    rng = np.random.default_rng(13)
    for _ in range(5):
        state = rng.uniform(-1.2, 1.2, size=2 * len(system.coordinates))
        point = dict(zip(symbols, list(state) + [values[str(p)] for p in system.parameters] + [0.3]))
        point = {k: se.Float(float(v)) for k, v in point.items()}
        for a, b in zip(fast.forcing, lagrange.forcing):
            x, y = float(a.xreplace(point).evalf()), float(b.xreplace(point).evalf())
            assert x == pytest.approx(y, rel=SAME_FORCING, abs=SAME_FORCING)

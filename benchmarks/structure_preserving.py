"""µs per step and energy error after 10⁶ steps: implicit midpoint, discrete gradient, Störmer–Verlet vs RK4.

Run from the repository root: ``python benchmarks/structure_preserving.py``. Models: the
2-DOF mass-spring in Hamiltonian form (Example 17) and the double pendulum (Lagrangian,
in (q, p) after the Legendre transform for the implicit midpoint rule, and with the explicit
H = ½ pᵀM⁻¹p + V of ``double_pendulum_hamiltonian.yaml`` for the discrete gradient). Step h = 0.01;
the energy error is max |H − H(0)| / |H(0)| over the run. Each run is timed after a warm-up
that compiles the loop.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from mechc.pipeline import compile_model  # noqa: E402
from mechc.simulate import RK4, DiscreteGradient, ImplicitMidpoint, StormerVerlet  # noqa: E402

STEPS = 1_000_000
H = 0.01


def _double_pendulum_legendre(tmp: Path) -> Path:
    text = (ROOT / "models" / "double_pendulum.yaml").read_text().replace("name: double_pendulum", "name: dp_legendre")
    path = tmp / "dp_legendre.yaml"
    path.write_text(text + "formulation: hamiltonian\n")
    return path


def measure(compiled, integrator, energy="H"):
    compiled.simulate(integrator=integrator, duration=10 * H, dt=10 * H)  # compile
    started = time.perf_counter()
    run = compiled.simulate(integrator=integrator, duration=STEPS * H, dt=STEPS * H / 100, max_steps=2 * STEPS)
    elapsed = time.perf_counter() - started
    E = run.column(energy)
    return 1e6 * elapsed / run.steps, float(np.max(np.abs(E - E[0])) / abs(E[0]))


def main() -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        cases = [
            ("2-DOF (Hamiltonian)", compile_model(ROOT / "models" / "mass_spring_2dof_hamiltonian.yaml"), "H",
             [RK4(step=H), ImplicitMidpoint(step=H), DiscreteGradient(step=H), StormerVerlet(step=H)]),
            ("double pendulum (Lagrange)", compile_model(ROOT / "models" / "double_pendulum.yaml"), "E",
             [RK4(step=H), ImplicitMidpoint(step=H)]),
            ("double pendulum (Legendre, q p)", compile_model(_double_pendulum_legendre(Path(tmp))), "H",
             [RK4(step=H), ImplicitMidpoint(step=H)]),
            ("double pendulum (explicit H)", compile_model(ROOT / "models" / "double_pendulum_hamiltonian.yaml"), "H",
             [RK4(step=H), ImplicitMidpoint(step=H), DiscreteGradient(step=H)]),
        ]
        print(f"{'model':34s} {'integrator':18s} {'us/step':>9s} {'max |dH|/|H0| after 1e6 steps':>32s}")
        for label, compiled, energy, integrators in cases:
            for integrator in integrators:
                us, error = measure(compiled, integrator, energy)
                print(f"{label:34s} {integrator.name:18s} {us:9.3f} {error:32.3e}")


if __name__ == "__main__":
    main()

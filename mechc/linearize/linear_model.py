"""The linear model ẋ = A x + B u, y = C x + D u at an operating point, with names and units.

x are the model's states (independent ones for a constrained model, :mod:`.independent`), u
its ``inputs:`` (each an additive perturbation of the input's expression, :mod:`.inputs`),
y its ``outputs:``. Exports: python-control ``StateSpace`` (extra ``mechc[control]``),
``.npz`` and JSON.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .modes import modes_of


@dataclass(frozen=True)
class LinearModel:
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    state_units: tuple[str | None, ...]
    output_units: tuple[str | None, ...]
    t: float
    x: dict  # the operating point: every state of the model (also dependent ones) -> value
    parameters: dict
    inputs: dict  # input values at the point
    model: str = ""
    reduced_from: tuple[str, ...] = field(default=())  # all states, when constrained
    basis: np.ndarray | None = None  # δx (every state) = basis @ δx (these states), when constrained

    def modes(self):
        return modes_of(self.A)

    def eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)

    def to_statespace(self):
        """A ``control.StateSpace`` with the names (needs ``pip install mechc[control]``)."""
        try:
            import control
        except ImportError as error:  # pragma: no cover - the extra is installed in the test env
            raise ImportError("the export to python-control needs `pip install 'mechc[control]'`") from error
        if not self.input_names:  # python-control 0.10 refuses D of shape (p, 0)
            raise ValueError(f"the model `{self.model}` has no inputs; python-control's StateSpace needs at least one "
                             "(declare the actuation under `inputs:`)")
        return control.ss(self.A, self.B, self.C, self.D, states=list(self.state_names),
                          inputs=list(self.input_names) or None, outputs=list(self.output_names) or None,
                          name=self.model or None)  # fmt: skip

    def as_dict(self) -> dict:
        return {
            "model": self.model,
            "t": self.t,
            "operating_point": {"state": self.x, "inputs": self.inputs, "parameters": self.parameters},
            "states": [{"name": n, "unit": u} for n, u in zip(self.state_names, self.state_units)],
            "inputs": list(self.input_names),
            "outputs": [{"name": n, "unit": u} for n, u in zip(self.output_names, self.output_units)],
            "reduced_from": list(self.reduced_from),
            "A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist(), "D": self.D.tolist(),
            "modes": [m.as_dict(self.state_names) for m in self.modes()],
        }  # fmt: skip

    def to_json(self) -> str:
        return json.dumps(self.as_dict(), indent=2, allow_nan=False)

    def npz_arrays(self) -> dict:
        return {
            "A": self.A, "B": self.B, "C": self.C, "D": self.D,
            "state_names": np.array(self.state_names, dtype=str), "input_names": np.array(self.input_names, dtype=str),
            "output_names": np.array(self.output_names, dtype=str),
            "x0": np.array(list(self.x.values())), "t": np.array(self.t),
        }  # fmt: skip

    def save(self, path: str | Path) -> None:
        """Write ``.npz`` or ``.json`` (by the suffix), atomically."""
        from ..log.atomic import atomic_output

        path = Path(path)
        with atomic_output(path, "wb") as handle:
            if path.suffix == ".npz":
                np.savez(handle, **self.npz_arrays())
            else:
                handle.write(self.to_json().encode())

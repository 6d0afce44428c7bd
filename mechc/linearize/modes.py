"""Modes of ẋ = A x: eigenvalues λ, natural frequencies ω_n = |λ|, damping ratios ζ = −Re λ / |λ|,
time constants τ = −1/Re λ (of decaying modes), and mode shapes (eigenvectors scaled to a largest
entry of 1, that entry real and positive), one mode per conjugate pair. A real or imaginary part
below 1e-12 max(|λ|, 1) is rounding and counts as 0."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mode:
    eigenvalue: complex
    natural_frequency: float  # rad/s
    damping_ratio: float
    time_constant: float  # s; inf for a mode on the imaginary axis, negative for a growing one
    shape: np.ndarray  # complex, one entry per state

    @property
    def stable(self) -> bool:
        return self.eigenvalue.real < 0

    def as_dict(self, state_names) -> dict:
        def number(value: float):
            if np.isnan(value):
                return None
            return value if np.isfinite(value) else ("inf" if value > 0 else "-inf")

        return {
            "eigenvalue": {"re": float(self.eigenvalue.real), "im": float(self.eigenvalue.imag)},
            "natural_frequency_rad_s": float(self.natural_frequency),
            "frequency_hz": float(self.natural_frequency / (2 * np.pi)),
            "damping_ratio": number(float(self.damping_ratio)),
            "time_constant_s": number(float(self.time_constant)),
            "shape": {name: {"abs": float(abs(c)), "phase_deg": float(np.degrees(np.angle(c)))}
                      for name, c in zip(state_names, self.shape)},  # fmt: skip
        }


def modes_of(A: np.ndarray) -> list[Mode]:
    """One Mode per real eigenvalue and per conjugate pair (the one with Im λ ≥ 0), slowest first."""
    values, vectors = np.linalg.eig(A)
    scale = max(np.abs(values).max(initial=0.0), 1.0)
    modes = []
    for k, value in enumerate(values):
        if value.imag < -1e-12 * scale:
            continue
        if abs(value.imag) <= 1e-12 * scale:
            value = complex(value.real, 0.0)
        if abs(value.real) <= 1e-12 * scale:  # rounding of a conservative (undamped) mode
            value = complex(0.0, value.imag)
        vector = vectors[:, k]
        largest = vector[np.argmax(np.abs(vector))]
        shape = vector / largest if largest != 0 else vector
        magnitude = abs(value)
        zeta = (0.0 - value.real) / magnitude if magnitude > 0 else float("nan")
        tau = -1.0 / value.real if value.real != 0 else float("inf")
        modes.append(Mode(complex(value), magnitude, zeta, tau, shape))
    modes.sort(key=lambda m: (m.natural_frequency, m.eigenvalue.real))
    return modes

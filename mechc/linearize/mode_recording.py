"""A rerun recording of each mode shape: x(t) = x₀ + a Re(φ e^{iωt}), the modes one after another.

Mode k (eigenvalue σ + iω, shape φ over the linear model's states, mapped to every state of the
model through the independent-state basis of a constrained model) runs for two of its damped
periods 2π/ω, or two seconds for a real mode (then x₀ + a φ sin(πt)); the amplitude a makes the
largest position entry ``amplitude`` (of its unit). The model's bodies, plots and outputs show
the motion as for a run; a text entity ``modes`` lists which time span shows which mode.
"""

from __future__ import annotations

import math

import numpy as np


def mode_trajectory(compiled, linear, *, amplitude: float = 0.1, samples: int = 120):
    """The Trajectory of every mode of ``linear`` (a LinearModel of ``compiled``), back to back; and its legend."""
    from ..simulate.outcome import Outcome
    from ..simulate.trajectory import Trajectory

    names = compiled.state_names
    x0 = np.array([linear.x[n] for n in names])
    basis = linear.basis if linear.basis is not None else np.eye(len(names))
    positions = [i for i, n in enumerate(names) if not n.endswith("_dot")] or list(range(len(names)))
    times, states, legend, start = [], [], [], 0.0
    for k, mode in enumerate(linear.modes()):
        shape = basis @ mode.shape
        scale = np.abs(shape[positions]).max()
        if scale == 0:
            continue
        shape = shape * (amplitude / scale)
        omega = abs(mode.eigenvalue.imag)
        span = 2 * (2 * math.pi / omega) if omega > 0 else 2.0
        local = np.linspace(0.0, span, samples)
        if omega > 0:
            motion = np.real(np.outer(np.exp(1j * omega * local), shape))
        else:
            motion = np.outer(np.sin(math.pi * local / (span / 2)), np.real(shape))
        times.append(start + local)
        states.append(x0 + motion)
        legend.append(f"t = {start:.4g} .. {start + span:.4g} s: mode {k + 1}, eigenvalue {_complex(mode.eigenvalue)}, "
                      f"omega_n = {mode.natural_frequency:.6g} rad/s, zeta = {mode.damping_ratio:.4g}")  # fmt: skip
        start += span * 1.05
    times = np.concatenate(times) if times else np.zeros(1)
    states = np.vstack(states) if states else x0[None, :]
    p = np.array([linear.parameters[n] for n in compiled.parameter_names])
    observed = np.empty((len(times), len(compiled.observed_names)))
    for row, (t, x) in enumerate(zip(times, states)):
        compiled.kernels.observe(float(linear.t), np.ascontiguousarray(x), p, observed[row])
    trajectory = Trajectory(
        model_name=compiled.name, times=times, states=states, observed=observed, state_names=names,
        observed_names=compiled.observed_names, parameters=dict(linear.parameters), integrator="mode shapes",
        outcome=Outcome.finished, outcome_time=float(times[-1]), units=dict(compiled.units),
        source_text=compiled.source_text, notes=tuple(legend),
    )  # fmt: skip
    return trajectory, legend


def write_mode_recording(compiled, linear, path, *, amplitude: float = 0.1):
    """Write the modes' recording to ``path`` (atomically, as ``write_rrd``)."""
    from ..log import write_rrd

    trajectory, legend = mode_trajectory(compiled, linear, amplitude=amplitude)

    def log_legend(recording):
        import rerun as rr

        recording.log("modes", rr.TextDocument("\n".join(legend)), static=True)

    return write_rrd(trajectory, path, model=compiled, extra_logger=log_legend)


def _complex(value: complex) -> str:
    return f"{value.real:.6g}" + (f" ± {abs(value.imag):.6g}i" if value.imag else "")

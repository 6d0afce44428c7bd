"""``mechc linearize FILE`` and ``mechc trim FILE``: operating points, exact A, B, C, D and modes."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError, SimulationError
from ._report import fail

_SET = typer.Option("--set", help="name=value: a parameter, or a state of the starting point.", show_default=False)


def _compiled_and_start(file: Path, assignments: list[str]):
    from ..pipeline import compile_model
    from .overrides import parse_assignments, split_overrides

    compiled = compile_model(file)
    parameters, state = split_overrides(compiled, parse_assignments(assignments))
    p = dict(zip(compiled.parameter_names, compiled.parameter_defaults))
    p.update(parameters)
    x = compiled.initial_state_at(_vector(compiled, p)).copy()
    for name, value in state.items():
        x[compiled.state_names.index(name)] = value
    return compiled, parameters, x


def _vector(compiled, values: dict):
    import numpy as np

    return np.array([values[n] for n in compiled.parameter_names], dtype=float)


def trim(
    file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)],
    assignments: Annotated[list[str], _SET] = [],  # noqa: B006 - typer's list option
    json_path: Annotated[Path | None, typer.Option("--json", help="Write the point as JSON (for --at FILE).")] = None,
) -> None:
    """Find an operating point where the `trim:` section's state derivatives vanish (default: all, every state free)."""
    from ..linearize.trim_problem import trim as solve

    try:
        compiled, parameters, x = _compiled_and_start(file, assignments)
        result = solve(compiled, parameters=parameters, x=x)
    except MechcError as error:
        raise fail(error) from None
    point = trim_point(compiled, result)
    typer.echo(f"trim point of {compiled.name} after {result.iterations} iterations "
               f"(largest residual {result.largest_residual:.3g}):")  # fmt: skip
    for name, value in result.free.items():
        typer.echo(f"  {name:>20} = {value:.10g}")
    typer.echo("residuals: " + ", ".join(f"{k} = {v:.3g}" for k, v in result.residual.items()))
    if json_path is not None:
        _write_text(json_path, json.dumps(point, indent=2))


def trim_point(compiled, result) -> dict:
    """The point as JSON data: t, every state, every model parameter, input perturbations, residuals."""
    n_param = len(compiled.parameter_names)
    return {
        "model": compiled.name,
        "t": result.t,
        "state": dict(zip(compiled.state_names, map(float, result.x))),
        "parameters": dict(zip(compiled.parameter_names, map(float, result.p[:n_param]))),
        "input_perturbations": {k: float(v) for k, v in zip(compiled.model.inputs, result.p[n_param:])},
        "free": result.free,
        "residual": result.residual,
    }


def linearize(
    file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)],
    at: Annotated[str, typer.Option("--at", help="initial (default), trim (solve the `trim:` section first), "
                                    "or a JSON file with `state` (and `parameters`, `t`), as `mechc trim --json` writes.")] = "initial",
    assignments: Annotated[list[str], _SET] = [],  # noqa: B006
    json_path: Annotated[Path | None, typer.Option("--json", help="Write A, B, C, D, names, units and modes as JSON.")] = None,
    npz_path: Annotated[Path | None, typer.Option("--npz", help="Write A, B, C, D and the names as .npz.")] = None,
    latex: Annotated[bool, typer.Option("--latex", help="Also print A and B as LaTeX: as formulas of the state "
                                        "and parameters for a small unconstrained model, else at the point.")] = False,
    modes_rrd: Annotated[Path | None, typer.Option("--modes-rrd", help="Write a rerun recording animating each "
                                                   "mode shape (with the model's bodies, if any).")] = None,
    equilibrium: Annotated[bool, typer.Option("--equilibrium", help="Refuse a point that is not an equilibrium "
                                              "(|xdot| > 1e-9 relative), naming the largest state derivative.")] = False,
) -> None:
    """The exact linear model ẋ = A x + B u, y = C x + D u (u: the model's inputs, y: its outputs) and its modes."""
    import numpy as np

    from ..linearize.linearisation import linearize as linear_model

    try:
        compiled, parameters, x = _compiled_and_start(file, assignments)
        t = 0.0
        if at == "trim":
            from ..linearize.trim_problem import trim as solve

            result = solve(compiled, parameters=parameters, x=x)
            x, t = result.x, result.t
            n_param = len(compiled.parameter_names)
            parameters = dict(zip(compiled.parameter_names, map(float, result.p[:n_param])))
            if np.any(result.p[n_param:] != 0):
                typer.echo("note: the trim moved inputs by " + ", ".join(
                    f"{k} {v:+.6g}" for k, v in zip(compiled.model.inputs, result.p[n_param:])), err=True)
        elif at != "initial":
            x, t, parameters = _read_point(Path(at), compiled, x, parameters)
        model = linear_model(compiled, x=x, t=t, parameters=parameters, equilibrium=1e-9 if equilibrium else None)
    except MechcError as error:
        raise fail(error) from None
    typer.echo(format_linear_model(model))
    if latex:
        from ..linearize.symbolic import latex_of

        try:
            formulas = latex_of(compiled.model)
        except MechcError as error:
            raise fail(error) from None
        typer.echo(formulas if formulas is not None else "% (too large for formulas: A and B at the point)\n" + latex_matrices(model))
    if json_path is not None:
        _write_text(json_path, model.to_json())
    if npz_path is not None:
        model.save(npz_path if npz_path.suffix == ".npz" else npz_path.with_suffix(".npz"))
    if modes_rrd is not None:
        from ..linearize.mode_recording import write_mode_recording

        try:
            write_mode_recording(compiled, model, modes_rrd)
        except MechcError as error:
            raise fail(error) from None
        typer.echo(f"wrote {modes_rrd}")


def _read_point(path: Path, compiled, x, parameters):
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        state = data.get("state", {})
        x = x.copy()
        for name, value in state.items():
            if name not in compiled.state_names:
                raise SimulationError(f"{path}: `{name}` is not a state of {compiled.name}; states: {', '.join(compiled.state_names)}")
            x[compiled.state_names.index(name)] = float(value)
        parameters = {**parameters, **{k: float(v) for k, v in data.get("parameters", {}).items()}}
        return x, float(data.get("t", 0.0)), parameters
    except (OSError, ValueError, TypeError, AttributeError) as error:
        raise SimulationError(f"--at {path}: cannot read the operating point ({error}); give `initial`, `trim` or "
                              "a JSON file like the one `mechc trim --json` writes") from None  # fmt: skip


def _write_text(path: Path, text: str) -> None:
    from ..log.atomic import atomic_output

    with atomic_output(path, "wb") as handle:
        handle.write(text.encode())


def format_linear_model(model) -> str:
    """The matrices with their row and column names, then the modes table."""
    import numpy as np

    def block(name, matrix, rows, columns):
        if matrix.size == 0:
            return [f"{name}: (empty)"]
        width = max([12] + [len(c) + 1 for c in columns])
        lines = [f"{name}:", " " * 16 + "".join(f"{c:>{width}}" for c in columns)]
        lines += [f"{r:>16}" + "".join(f"{v:>{width}.6g}" for v in row) for r, row in zip(rows, matrix)]
        return lines

    units = [f"{n} [{u}]" if u else n for n, u in zip(model.state_names, model.state_units)]
    lines = [f"linear model of {model.model} at t = {model.t:g}: " + ", ".join(f"{k} = {v:.6g}" for k, v in model.x.items())]
    if model.reduced_from:
        from ..linearize.attitude_error import is_error_state

        what = "quaternions as attitude errors" if any(map(is_error_state, model.state_names)) else "constrained"
        lines.append(f"{what}: in the independent states {', '.join(model.state_names)}")
    lines.append("states: " + ", ".join(units))
    lines += block("A", model.A, model.state_names, model.state_names)
    lines += block("B", model.B, model.state_names, model.input_names)
    lines += block("C", model.C, model.output_names, model.state_names)
    lines += block("D", model.D, model.output_names, model.input_names)
    lines.append("modes:")
    lines.append(f"{'eigenvalue':>28} {'omega_n [rad/s]':>16} {'f [Hz]':>10} {'zeta':>10} {'tau [s]':>10}  largest in")
    for mode in model.modes():
        ev = mode.eigenvalue
        text = f"{ev.real:.6g}" + (f" ± {abs(ev.imag):.6g}i" if ev.imag else "")
        largest = [model.state_names[i] for i in np.argsort(-np.abs(mode.shape))[:2] if abs(mode.shape[i]) > 1e-9]
        zeta = "" if math.isnan(mode.damping_ratio) else f"{mode.damping_ratio:.4g}"
        tau = "" if math.isinf(mode.time_constant) else f"{mode.time_constant:.4g}"
        lines.append(f"{text:>28} {mode.natural_frequency:>16.6g} {mode.natural_frequency / (2 * math.pi):>10.4g} "
                     f"{zeta:>10} {tau:>10}  {', '.join(largest)}")  # fmt: skip
    return "\n".join(lines)


def latex_matrices(model) -> str:
    """A and B at the operating point as LaTeX (bmatrix), states and inputs named in a comment."""

    def matrix(m):
        rows = [" & ".join(f"{v:.6g}" for v in row) for row in m]
        return "\\begin{bmatrix} " + r" \\ ".join(rows) + " \\end{bmatrix}"

    text = [f"% x = ({', '.join(model.state_names)}), u = ({', '.join(model.input_names)})", f"A = {matrix(model.A)}"]
    if model.B.size:
        text.append(f"B = {matrix(model.B)}")
    return "\n".join(text)

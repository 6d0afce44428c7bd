"""``mechc simulate FILE``: derive, compile, simulate and record a model."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from ..errors import MechcError
from ..schema.integrators import help_text as integrator_help
from ._report import EXIT_RUN_FAILED, StageTimer, console, error_console, fail, print_warnings
from ._sizes import parse_size
from .outputs import OutputTargets
from ._signals import interrupted_exit_code


def simulate(
    file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)],
    set_: Annotated[
        Optional[list[str]],
        typer.Option("--set", help="Override a parameter, initial coordinate or rate: --set m=2 --set theta=0.1."),
    ] = None,
    duration: Annotated[Optional[float], typer.Option(help="Simulated time in seconds.")] = None,
    dt: Annotated[Optional[float], typer.Option(help="Output interval in seconds.")] = None,
    integrator: Annotated[Optional[str], typer.Option(help=integrator_help())] = None,
    step: Annotated[Optional[float], typer.Option(help="Step of fixed-step integrators (default: dt).")] = None,
    rtol: Annotated[Optional[float], typer.Option(help="Relative tolerance of adaptive integrators.")] = None,
    atol: Annotated[Optional[float], typer.Option(help="Absolute tolerance of adaptive integrators.")] = None,
    max_step: Annotated[
        Optional[float], typer.Option(help="Largest step of dopri5 (default: the duration), e.g. to resolve stop conditions.")
    ] = None,
    max_steps: Annotated[Optional[int], typer.Option(help="Stop after this many steps.")] = None,
    max_memory: Annotated[
        Optional[str],
        typer.Option(help="Refuse a run whose rows need more memory than this (default 2GiB), e.g. 8GB."),
    ] = None,
    out: Annotated[Optional[Path], typer.Option(help="The .rrd file (default: <model name>.rrd).")] = None,
    csv: Annotated[Optional[Path], typer.Option(help="Also write the table as CSV (`-`: standard output).")] = None,
    parquet: Annotated[Optional[Path], typer.Option(help="Also write the table as Parquet.")] = None,
    no_rrd: Annotated[bool, typer.Option("--no-rrd", help="Do not write the .rrd recording.")] = False,
    body_columns: Annotated[
        Optional[bool],
        typer.Option("--body-columns/--no-body-columns",
                     help="Body poses and angular velocities in the CSV/Parquet tables (default: up to 6 bodies)."),
    ] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Print only the summary.")] = False,
    project: Annotated[
        Optional[bool],
        typer.Option("--project/--no-project", help="Project the state onto the constraints after every step."),
    ] = None,
    project_initial: Annotated[
        bool, typer.Option("--project-initial", help="Project an initial state that violates the constraints.")
    ] = False,
) -> None:
    """Simulate a model and write a rerun recording (and optionally CSV/Parquet).

    Exit code 0 when the run reached its end time or a stop condition, 1 when it
    ended early (blow-up, singular mass matrix, max steps; the partial results are
    still written), 2 when the model or an option is invalid, 130 when interrupted
    by Ctrl-C (143 by SIGTERM; a run stops at once and its rows so far are written).
    """
    # With --csv -, the table is standard output: every message goes to standard error.
    out_console = error_console() if csv is not None and str(csv) == "-" else console()
    timer = StageTimer(out_console, quiet=quiet)
    try:
        constraints = {"constraint_projection": project, "project_initial": project_initial or None}
        steps = {"step": step, "rtol": rtol, "atol": atol, "max_step": max_step}
        limits = {"max_steps": max_steps, "max_memory": parse_size(max_memory) if max_memory is not None else None}
        outputs = {"out": out, "csv": csv, "parquet": parquet, "no_rrd": no_rrd, "body_columns": body_columns}
        compiled, run, targets = _run(file, timer, set_ or [], duration, dt, integrator, steps, limits, outputs,
                                      constraints)  # fmt: skip
        with timer.stage("write", "writing outputs"):
            written = targets.write(compiled, run)
    except MechcError as error:
        raise fail(error) from None
    except KeyboardInterrupt:
        print("Interrupted; outputs not finished were not written (none is left half-written).", file=sys.stderr)
        raise typer.Exit(interrupted_exit_code()) from None
    _summary(out_console, run, written)
    if run.outcome.name == "interrupted":
        raise typer.Exit(interrupted_exit_code())
    if not run.outcome.ok:
        raise typer.Exit(EXIT_RUN_FAILED)


def _run(file, timer, assignments, duration, dt, integrator, step_options, limits, outputs, constraints=None):
    from ..codegen import generate, load_cached
    from ..check import check_equations
    from ..codegen.module_loader import default_cache_dir
    from ..simulate.prepare import prepare, summary
    from ..pipeline import derive_model, load_model
    from ..simulate import simulate as run_simulation
    from ..simulate.integrators import integrator_from_settings
    from .overrides import parse_assignments, split_overrides

    with timer.stage("load", "reading and validating the model"):
        model = load_model(file)
        values = parse_assignments(assignments)
        _check_step(step_options.get("step"), dt if dt is not None else model.simulation.dt)
        targets = OutputTargets.from_options(model.name, **outputs)
        targets.check()
    with timer.stage("derive", "deriving the equations of motion"):
        compiled = load_cached(model)
        equations = derive_model(model) if compiled is None else None
    with timer.stage("compile", "loading the cached kernels" if compiled is not None else "generating kernels") as stage:
        if compiled is None:
            stage.update("generating the kernels' source (CSE, printing)")
            compiled = generate(equations, model)
        print_warnings(compiled.warnings)
        check_equations(compiled, model, project_initial=bool((constraints or {}).get("project_initial")))
        parameters, initial = split_overrides(compiled, values)
        chosen = _with_options(integrator_from_settings(model.simulation, integrator), **step_options)
        # Compile (or load from numba's cache) the kernels and the driver now, so "simulate" times only the run.
        projection = (constraints or {}).get("constraint_projection")
        projection = model.simulation.constraint_projection if projection is None else projection
        prepared = prepare(compiled, chosen, projection=bool(projection), report=stage.update)
        stage.summary = summary(prepared, default_cache_dir())
    with timer.stage("simulate", f"simulating with {chosen.name}"):
        run = run_simulation(
            compiled,
            parameters=parameters,
            initial_state=initial or None,
            duration=duration,
            dt=dt,
            integrator=chosen,
            **limits,
            **(constraints or {}),
        )
    for note in run.notes:
        print_warnings((note,))
    return compiled, run, targets


def _check_step(step, dt) -> None:
    """``--step`` must not exceed the output interval, as ``simulate.step`` in a model must not."""
    from ..errors import SimulationError

    if step is not None and step > dt:
        raise SimulationError(
            f"--step ({step:g}) must not exceed dt ({dt:g}): fixed-step integrators take at least one step per "
            "logged row. Use a --step <= --dt (a larger --dt logs fewer rows)."
        )


def _with_options(chosen, **options):
    """The integrator with the command-line settings it takes (``--step`` for fixed-step ones, ...)."""
    from dataclasses import asdict, fields

    from ..errors import SimulationError
    from ..simulate.integrators import integrator_from_name

    accepted = {f.name for f in fields(chosen)}
    given = {k: v for k, v in options.items() if v is not None}
    ignored = sorted(set(given) - accepted)
    if ignored:
        takes = ", ".join(_option(name) for name in sorted(accepted & set(options))) or "none of them"
        raise SimulationError(
            f"{_option(ignored[0])} does not apply to the integrator `{chosen.name}`; it takes {takes}. "
            "Drop the option or choose another --integrator."
        )
    return integrator_from_name(chosen.name, **{**asdict(chosen), **given}) if given else chosen


def _option(setting: str) -> str:
    """``max_step`` -> ``--max-step``: a setting by its command-line name."""
    return "--" + setting.replace("_", "-")


def _summary(out, run, written) -> None:
    import numpy as np

    H = run.column("H")
    finite = H[np.isfinite(H)]
    drift = float(np.max(np.abs(finite - finite[0]))) if finite.size else float("nan")
    scale = max(float(np.max(np.abs(finite))) if finite.size else 0.0, 1e-300)
    from rich.markup import escape

    energy = f"energy H drift {drift:.3g} (relative {drift / scale:.2g})"
    # Forces, port inputs or dissipation doing work: H is not conserved, the power balance is the check.
    powers = [run.column(n) for n in ("power", "supplied_power", "dissipated_power") if n in run.names]
    if any(np.nanmax(np.abs(w), initial=0.0) > 0.0 for w in powers):
        name = "power_balance_residual" if "power_balance_residual" in run.names else "power_residual"
        worst = float(np.nanmax(np.abs(run.column(name)), initial=0.0))
        energy = f"max |{name}| {worst:.3g} (non-conservative: H changes by the power balance)"
    style = "green" if run.outcome.ok else "red"
    out.print(f"[{style}]{escape(run.message)}[/{style}]")
    out.print(
        f"  {len(run.times)} rows, {run.steps} steps ({run.rejected_steps} rejected), "
        f"simulated in {run.wall_time:.3f} s; {energy}"
    )
    for path in written:
        out.print(f"  wrote {'standard output' if str(path) == '-' else escape(str(path))}")

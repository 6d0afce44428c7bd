"""``mechc simulate FILE``: derive, compile, simulate and record a model."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from ..errors import MechcError
from ..schema.integrators import help_text as integrator_help
from ._report import EXIT_RUN_FAILED, StageTimer, console, fail, print_warnings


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
    max_steps: Annotated[Optional[int], typer.Option(help="Stop after this many steps.")] = None,
    out: Annotated[Optional[Path], typer.Option(help="The .rrd file (default: <model name>.rrd).")] = None,
    csv: Annotated[Optional[Path], typer.Option(help="Also write the table as CSV.")] = None,
    parquet: Annotated[Optional[Path], typer.Option(help="Also write the table as Parquet.")] = None,
    no_rrd: Annotated[bool, typer.Option("--no-rrd", help="Do not write the .rrd recording.")] = False,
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
    still written), 2 when the model or an option is invalid.
    """
    out_console = console()
    timer = StageTimer(out_console, quiet=quiet)
    try:
        constraints = {"constraint_projection": project, "project_initial": project_initial or None}
        compiled, run = _run(file, timer, set_ or [], duration, dt, integrator, step, rtol, atol, max_steps,
                             constraints)  # fmt: skip
        with timer.stage("write", "writing outputs"):
            written = _write(compiled, run, out, csv, parquet, no_rrd)
    except MechcError as error:
        raise fail(error) from None
    _summary(out_console, run, written)
    if not run.outcome.ok:
        raise typer.Exit(EXIT_RUN_FAILED)


def _run(file, timer, assignments, duration, dt, integrator, step, rtol, atol, max_steps, constraints=None):
    from ..codegen import generate, load_cached
    from ..codegen.module_loader import default_cache_dir
    from ..simulate.prepare import prepare, summary
    from ..derive.sanity import check_initial_state
    from ..pipeline import derive_model, load_model
    from ..simulate import simulate as run_simulation
    from ..simulate.integrators import integrator_from_settings
    from .overrides import parse_assignments, split_overrides

    with timer.stage("load", "reading and validating the model"):
        model = load_model(file)
        values = parse_assignments(assignments)
    with timer.stage("derive", "deriving the equations of motion"):
        compiled = load_cached(model)
        equations = derive_model(model) if compiled is None else None
    with timer.stage("compile", "loading the cached kernels" if compiled is not None else "generating kernels") as stage:
        if compiled is None:
            stage.update("generating the kernels' source (CSE, printing)")
            compiled = generate(equations, model)
        print_warnings(compiled.warnings)
        check_initial_state(compiled, model, project_initial=bool((constraints or {}).get("project_initial")))
        parameters, initial = split_overrides(compiled, values)
        chosen = _with_options(integrator_from_settings(model.simulation, integrator), step=step, rtol=rtol, atol=atol)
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
            max_steps=max_steps,
            **(constraints or {}),
        )
    for note in run.notes:
        print_warnings((note,))
    return compiled, run


def _with_options(chosen, **options):
    """The integrator with the command-line settings it takes (``--step`` for fixed-step ones, ...)."""
    from dataclasses import asdict, fields

    from ..errors import SimulationError
    from ..simulate.integrators import integrator_from_name

    accepted = {f.name for f in fields(chosen)}
    given = {k: v for k, v in options.items() if v is not None}
    ignored = sorted(set(given) - accepted)
    if ignored:
        takes = ", ".join(f"--{name}" for name in sorted(accepted & set(options))) or "none of them"
        raise SimulationError(
            f"--{ignored[0]} does not apply to the integrator `{chosen.name}`; it takes {takes}. "
            "Drop the option or choose another --integrator."
        )
    return integrator_from_name(chosen.name, **{**asdict(chosen), **given}) if given else chosen


def _write(compiled, run, out, csv, parquet, no_rrd) -> list[Path]:
    from ..log import write_csv, write_parquet, write_rrd

    written = []
    if not no_rrd:
        target = out if out is not None else Path(f"{run.model_name}.rrd")
        inputs = {name: "inputs" for name in compiled.model.inputs}
        from ..log.rerun_bodies import body_logger

        bodies = body_logger(compiled, run)
        written.append(write_rrd(run, target, groups=inputs or None, extra_logger=bodies, spatial=bodies is not None))
    if csv is not None:
        written.append(write_csv(run, csv))
    if parquet is not None:
        written.append(write_parquet(run, parquet))
    return written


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
        out.print(f"  wrote {escape(str(path))}")

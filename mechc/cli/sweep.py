"""``mechc sweep MODEL [SWEEP]``: many runs of one model, one Parquet table of rows."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from ..errors import MechcError
from ..schema.integrators import help_text as integrator_help
from ._report import StageTimer, console, fail, print_warnings
from ._signals import interrupted_exit_code
from .run_progress import RunProgress

RRD_RUNS = 10
"""Runs overlaid in --out-rrd unless --rrd-runs chooses them: the first ten."""


def sweep(
    file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)],
    sweep_file: Annotated[
        Optional[Path], typer.Argument(help="A sweep file (the keys of a `sweep:` section); default: the model's.",
                                       show_default=False)] = None,  # fmt: skip
    grid: Annotated[Optional[list[str]], typer.Option(
        "--grid", help="A grid NAME=FORM:ARGS: l2=linspace:0.5,2,100, l2=logspace:0.1,10,5, m1=values:1,2.")] = None,
    draw: Annotated[Optional[list[str]], typer.Option(
        "--draw", help="A random draw NAME=DIST:ARGS (uniform, normal, lognormal, truncated_normal): g=normal:9.81,0.01.")] = None,
    runs: Annotated[Optional[int], typer.Option(help="Number of draws of the --draw names.")] = None,
    seed: Annotated[Optional[int], typer.Option(help="Seed of the random draws (default: the sweep's, else 0).")] = None,
    latin_hypercube: Annotated[bool, typer.Option("--latin-hypercube", help="Draw --draw names as a Latin hypercube.")] = False,
    zip_grids: Annotated[bool, typer.Option("--zip", help="Zip the --grid values instead of crossing them.")] = False,
    summary: Annotated[Optional[list[str]], typer.Option(
        "--summary", help="A summary NAME=REDUCTION:QUANTITY (replaces the sweep's): E_drift=drift:E, "
                          "theta_max=max_abs:theta.")] = None,
    out: Annotated[Optional[Path], typer.Option(help="The Parquet table (default: <model name>_sweep.parquet).")] = None,
    trajectories: Annotated[Optional[Path], typer.Option(
        help="Also keep full runs (all, or the sweep's `trajectories: {runs}`) as a Parquet dataset in this folder.")] = None,
    out_rrd: Annotated[Optional[Path], typer.Option(
        "--out-rrd", help="A rerun recording: chosen runs overlaid, summaries against the swept values.")] = None,
    rrd_runs: Annotated[Optional[str], typer.Option(help="Runs to overlay in --out-rrd, e.g. 0,5,9 (default: the first 10).")] = None,
    threads: Annotated[Optional[int], typer.Option(help="Worker threads (default: every core).")] = None,
    dask: Annotated[Optional[str], typer.Option(help="Run on Dask: a scheduler address, or `local` for a LocalCluster.")] = None,
    duration: Annotated[Optional[float], typer.Option(help="Simulated time in seconds.")] = None,
    dt: Annotated[Optional[float], typer.Option(help="Output interval in seconds.")] = None,
    integrator: Annotated[Optional[str], typer.Option(help=integrator_help())] = None,
    step: Annotated[Optional[float], typer.Option(help="Step of fixed-step integrators (default: dt).")] = None,
    max_steps: Annotated[Optional[int], typer.Option(help="Stop each run after this many steps.")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Print only the summary.")] = False,
) -> None:
    """Run a model once per row of a sweep and write one Parquet table (inputs, summaries, outcome, steps, wall time).

    Exit code 0 when every run reached its end time or a stop condition, 1 when some ended
    early (their rows say how), 2 when the model, the sweep or an option is invalid (before
    anything runs), 130 when interrupted by Ctrl-C (every finished row is written).
    """
    out_console = console()
    timer = StageTimer(out_console, quiet=quiet)
    try:
        session = _prepare(file, sweep_file, timer, grid or [], draw or [], runs, seed, latin_hypercube, zip_grids,
                           summary or [], trajectories, {"duration": duration, "dt": dt, "integrator": integrator, "step": step,
                                          "max_steps": max_steps})  # fmt: skip
        written, result_table, interrupted = _execute(session, timer, out_console, out, trajectories, out_rrd,
                                                      rrd_runs, threads, dask, quiet)  # fmt: skip
    except MechcError as error:
        raise fail(error) from None
    _summary(out_console, result_table, written, interrupted)
    if interrupted:
        raise typer.Exit(interrupted_exit_code())
    outcomes = set(result_table.column("outcome").to_pylist())
    if outcomes - {"finished", "stop_condition"}:
        raise typer.Exit(1)


class _Session:
    def __init__(self, compiled, description, plan, options, summaries):
        self.compiled, self.description, self.plan, self.options, self.summaries = (
            compiled, description, plan, options, summaries)  # fmt: skip


def _prepare(file, sweep_file, timer, grids, draws, runs, seed, latin_hypercube, zipped, summary_options, trajectories,
             overrides):  # fmt: skip
    from ..errors import ModelError, SimulationError
    from ..pipeline import compile_model, load_model
    from ..schema.sweep_section import least_row_bytes
    from ..sweep.description import check_sweep, sweepable_names
    from .simulate import _check_step, _with_options
    from ..sweep.summaries import SummarySource, from_items, summary_function
    from .sweep_options import description_from_options, load_sweep_file, summaries_from_options

    with timer.stage("load", "reading and validating the model and the sweep"):
        model = load_model(file)  # checks the model's own sweep: section too
        names = sweepable_names(model.source.data)
        row_bytes = least_row_bytes(model.source.data)
        _check_step(overrides.get("step"), overrides.get("dt") or model.simulation.dt)
        from_options = description_from_options(grids, draws, runs=runs, seed=seed, latin_hypercube=latin_hypercube,
                                                zipped=zipped)  # fmt: skip
        if seed is not None and seed < 0:
            raise SimulationError(f"--seed must be a whole number >= 0; got {seed}. Example: --seed 42")
        if from_options is not None and sweep_file is not None:
            raise SimulationError("give the sweep either as a SWEEP file or with --grid/--draw, not both")
        summaries = None
        if sweep_file is not None:
            description = load_sweep_file(sweep_file, names, row_bytes, trajectories is not None)
            if description.get("summaries") is not None:
                summaries = SummarySource(sweep_file.read_text(encoding="utf-8"), str(sweep_file), ("summaries",))
        elif from_options is not None:
            problems = check_sweep(from_options, names, lambda loc, key: None, row_bytes=row_bytes,
                                   trajectories=trajectories is not None)  # fmt: skip
            if problems:
                raise ModelError(problems)
            description = from_options
        elif model.source.data.get("sweep") is not None:
            description = dict(model.source.data["sweep"])
            problems = check_sweep(description, names, lambda loc, key: model.source.key_span(("sweep", *loc)) if key
                                   else model.source.span(("sweep", *loc)), row_bytes=row_bytes,
                                   trajectories=trajectories is not None)  # fmt: skip
            if problems:
                raise ModelError(problems)
            if description.get("summaries") is not None:
                summaries = SummarySource(model.source.text, model.source.file, ("sweep", "summaries"))
        else:
            raise SimulationError(f"`{file}` has no `sweep:` section: give a SWEEP file, or --grid/--draw, "
                                  "e.g. --grid l=linspace:0.5,2.0,20")  # fmt: skip
        if seed is not None:
            description = {**description, "seed": seed}
        if summary_options:
            summaries = from_items(summaries_from_options(summary_options))
    with timer.stage("compile", "loading or compiling the model"):
        compiled = compile_model(model)
        print_warnings(compiled.warnings)
        from ..simulate.integrators import integrator_from_settings
        from ..simulate.prepare import prepare
        from ..sweep.plan import plan_sweep
        from ..sweep.runner import split_names

        chosen = _with_options(integrator_from_settings(model.simulation, overrides.get("integrator")),
                               step=overrides.get("step"))  # fmt: skip
        prepare(compiled, chosen, projection=bool(model.simulation.constraint_projection))
        plan = plan_sweep(description)
        split_names(compiled, plan.names)
        options = {"integrator": chosen, **{k: overrides[k] for k in ("duration", "dt", "max_steps")
                                            if overrides.get(k) is not None}}  # fmt: skip
        if trajectories is not None:
            _check_trajectory_size(compiled, description, plan.runs, options)
        summary_function(compiled, summaries)  # every summary read (located errors) before anything runs
    return _Session(compiled, description, plan, options, summaries)


def _check_trajectory_size(compiled, description, runs, options) -> None:
    """The exact size of the kept trajectories (validation bounded it from below) against their max_size."""
    from ..errors import SimulationError
    from ..simulate.run_size import format_bytes, output_rows
    from ..sweep.description import DEFAULT_TRAJECTORY_SIZE, kept_runs, parse_size

    settings = compiled.settings
    setting = description.get("trajectories") or {}
    rows = output_rows(options.get("duration") or settings.duration, options.get("dt") or settings.dt)
    needed = kept_runs(setting, runs) * rows * (1 + len(compiled.state_names) + len(compiled.observed_names)) * 8
    bound = parse_size(setting.get("max_size")) if "max_size" in setting else DEFAULT_TRAJECTORY_SIZE
    if needed > bound:
        raise SimulationError(
            f"the kept trajectories need {format_bytes(needed)}, more than max_size = {format_bytes(bound)}: keep "
            "fewer runs (`trajectories: {runs: [0, 10, 20]}` in the sweep), log fewer rows (--dt), or raise "
            "`trajectories: {max_size: ...}`"
        )


def _execute(session, timer, out_console, out, trajectories, out_rrd, rrd_runs, threads, dask, quiet):
    from ..sweep.summaries import summary_function
    from ..sweep.runner import SweepRunner
    from ..sweep.table import write_table
    from ..sweep.trajectories import TrajectoryDataset

    compiled, plan = session.compiled, session.plan
    names, summarize, observed = summary_function(compiled, session.summaries)
    chosen_rrd = _rrd_choice(rrd_runs, plan.runs) if out_rrd is not None else set()
    kept_rrd: dict[int, object] = {}
    dataset = TrajectoryDataset(trajectories, model=compiled) if trajectories is not None else None
    selection = (session.description.get("trajectories") or {}).get("runs", "all")
    keep_set = None if selection == "all" else set(selection)

    def keep(k: int, run) -> None:
        if dataset is not None and (keep_set is None or k in keep_set):
            dataset.keep(k, run)
        if k in chosen_rrd:
            kept_rrd[k] = run

    wants = (lambda k: (dataset is not None and (keep_set is None or k in keep_set)) or k in chosen_rrd)
    interrupted = False
    with timer.stage("sweep", f"running {plan.runs:,} runs") as stage:
        progress = RunProgress(out_console, plan.runs, quiet)
        if dask is not None:
            from ..sweep.distributed import client_for, run_on_dask

            client = client_for(dask)
            keeping = dataset is not None or bool(chosen_rrd)
            try:
                with progress:
                    table, interrupted = run_on_dask(client, compiled, plan, summaries=session.summaries,
                                                     options={**session.options, "threads": threads},
                                                     progress=progress.update, keep=keep if keeping else None,
                                                     keep_runs=wants)  # fmt: skip
                if interrupted:
                    print("Interrupted: writing the rows of every finished chunk.", file=sys.stderr)
            finally:
                client.close()
        else:
            keeping = dataset is not None or bool(chosen_rrd)
            runner = SweepRunner(compiled, plan, summaries=summarize, summary_names=names, threads=threads,
                                 keep=keep if keeping else None, keep_runs=wants, observe=observed or keeping,
                                 **session.options)  # fmt: skip
            try:
                with progress:
                    runner.run(progress.update)
            except KeyboardInterrupt:
                interrupted = True
                print("Interrupted: writing the rows of every finished run.", file=sys.stderr)
            table = runner.result.table()
        stage.summary = f"{table.num_rows:,} runs"
    written = []
    with timer.stage("write", "writing outputs"):
        path = out or Path(f"{compiled.name}_sweep.parquet")
        written.append(write_table(table.replace_schema_metadata(_metadata(session)), path))
        if dataset is not None:
            dataset.close()
            written.append(Path(trajectories))
        if out_rrd is not None:
            from ..sweep.recording import write_sweep_rrd

            written.append(write_sweep_rrd(out_rrd, table, kept_rrd, model_name=compiled.name, summary_names=names,
                                           swept_names=plan.names))  # fmt: skip
    return written, table, interrupted


def _rrd_choice(text: str | None, runs: int) -> set[int]:
    from ..errors import SimulationError

    if text is None:
        return set(range(min(RRD_RUNS, runs)))
    try:
        chosen = {int(part) for part in text.split(",")}
    except ValueError:
        chosen = {-1}
    if not chosen or min(chosen) < 0 or max(chosen) >= runs:
        raise SimulationError(f"--rrd-runs expects run indices from 0 to {runs - 1} separated by commas; got `{text}`")
    return chosen


def _metadata(session) -> dict[str, str]:
    import json

    from .. import __version__

    compiled = session.compiled
    return {"mechc_version": __version__, "model": compiled.name, "content_hash": compiled.content_hash,
            "sweep": json.dumps(session.description, sort_keys=True, default=str)}  # fmt: skip


def _summary(out, table, written, interrupted) -> None:
    from collections import Counter

    from rich.markup import escape

    counts = Counter(table.column("outcome").to_pylist())
    shown = ", ".join(f"{count:,} {name}" for name, count in counts.most_common())
    style = "green" if set(counts) <= {"finished", "stop_condition"} and not interrupted else "red"
    out.print(f"[{style}]{table.num_rows:,} runs{' (interrupted)' if interrupted else ''}: {escape(shown)}[/{style}]")
    for path in written:
        out.print(f"  wrote {escape(str(path))}")

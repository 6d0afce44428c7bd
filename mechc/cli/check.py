"""``mechc check PATH...``: what CI runs — every model's checks, in parallel processes."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Annotated, Optional

import typer

from ..schema.integrators import help_text as integrator_help
from ._report import EXIT_INVALID_MODEL, EXIT_RUN_FAILED
from ._signals import interrupted_exit_code


def check(
    paths: Annotated[list[Path], typer.Argument(help="Model files and directories (searched recursively).",
                                                show_default=False)],  # fmt: skip
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", help="Models run at once in worker processes "
                                                "(default: the machine's cores).")] = None,  # fmt: skip
    record: Annotated[bool, typer.Option(help="Write each model's reference run (golden/<model>.parquet).")] = False,
    exact: Annotated[bool, typer.Option(help="Compare with the references at zero tolerance (bit-identical).")] = False,
    junit: Annotated[Optional[Path], typer.Option(help="Write a JUnit XML report (one testcase per check).")] = None,
    json_: Annotated[Optional[Path], typer.Option("--json", help="Write every result as JSON.")] = None,
    annotations: Annotated[Optional[str], typer.Option(help="`github`: print GitHub Actions annotations "
                                                       "(the default when GITHUB_ACTIONS is set); `none`.")] = None,  # fmt: skip
    report: Annotated[Optional[Path], typer.Option(help="Write a recording and a Markdown summary of each "
                                                   "failing model into this directory.")] = None,  # fmt: skip
    set_: Annotated[Optional[list[str]], typer.Option("--set", help="Override a parameter, initial coordinate "
                                                      "or rate in every model: --set m=2.")] = None,  # fmt: skip
    integrator: Annotated[Optional[str], typer.Option(help=integrator_help())] = None,
    step: Annotated[Optional[float], typer.Option(help="Step of fixed-step integrators.")] = None,
    rtol: Annotated[Optional[float], typer.Option(help="Relative tolerance of adaptive integrators.")] = None,
    atol: Annotated[Optional[float], typer.Option(help="Absolute tolerance of adaptive integrators.")] = None,
    max_step: Annotated[Optional[float], typer.Option(help="Largest step of dopri5.")] = None,
    max_steps: Annotated[Optional[int], typer.Option(help="Stop each run after this many steps.")] = None,
) -> None:
    """Run every model's checks: its outcome, the default checks (finite rows, power balance),
    its declared `checks.expect` and its golden run.

    Prints one line per check with the measured value and the bound. Exit 0 when every
    check passes, 1 when a check fails, 2 when a model (or its checks or reference) is
    invalid, 130 when interrupted by Ctrl-C (143 by SIGTERM).
    """
    from ..regression.discover import discover
    from ..regression.runner import RunOptions

    if annotations not in (None, "github", "none"):
        typer.echo(f"--annotations must be `github` or `none`; got `{annotations}`", err=True)
        raise typer.Exit(EXIT_INVALID_MODEL)
    if jobs is not None and jobs < 1:
        typer.echo(f"--jobs must be at least 1; got {jobs}", err=True)
        raise typer.Exit(EXIT_INVALID_MODEL)
    started = time.perf_counter()
    most = _most_workers(paths, jobs)
    pool = _start_workers(most)
    try:
        files = discover(paths)
        if not files:
            typer.echo(f"no model files (YAML starting with `mechc:`) under {', '.join(map(str, paths))}", err=True)
            raise typer.Exit(EXIT_INVALID_MODEL)
        steps = (("step", step), ("rtol", rtol), ("atol", atol), ("max_step", max_step))
        options = RunOptions(record=record, integrator=integrator, max_steps=max_steps, assignments=tuple(set_ or ()),
                             step_options=steps, exact=exact, report_dir=str(report) if report else None)  # fmt: skip
        reports = _run_all(files, options, pool, most)
    finally:
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)
    _write_outputs(reports, junit, json_, annotations, report, time.perf_counter() - started)
    if any(r.interrupted for r in reports):
        typer.echo("interrupted; the remaining models were not checked", err=True)
        raise typer.Exit(interrupted_exit_code())
    if any(r.error is not None for r in reports):
        raise typer.Exit(EXIT_INVALID_MODEL)
    if not all(r.passed for r in reports):
        raise typer.Exit(EXIT_RUN_FAILED)


def _most_workers(paths: list[Path], jobs: int | None) -> int:
    """The worker processes ``mechc check`` may use, known before the files are found: ``-j`` (default:
    the cores), no more than the paths when they are all files."""
    most = jobs or _cores()
    return min(most, len(paths)) if all(not path.is_dir() for path in paths) else most


def _start_workers(count: int):
    """``count`` forked workers, started now (None for one).

    Before the fork the parent imports what every model's check needs on a warm cache
    (``regression.runner.WARM_IMPORTS``: the schema, the pipeline, numpy, llvmlite): once, shared by
    the workers, instead of once per worker (0.5 CPU s each, measured; on 2 busy cores that is wall
    time). Not numba: a warm run loads kernels and drivers without it, and a cold compile imports it
    in the worker that needs it. Modules that start threads when imported (pyarrow) are imported by
    each worker after the fork (``_worker_start``), so no thread of ours but OpenBLAS's (which
    handles the fork) runs at the fork.
    """
    if count <= 1:
        return None
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    _import(name for name in _warm_imports() if not name.startswith(_AFTER_FORK))
    pool = ProcessPoolExecutor(count, mp_context=multiprocessing.get_context("fork"), initializer=_worker_start,
                               initargs=(os.getpid(),))  # fmt: skip
    pool.submit(int)  # with fork, the first submission starts every worker (`int()` does nothing)
    return pool


_AFTER_FORK = ("pyarrow",)  # start a thread when imported (jemalloc's)


def _warm_imports() -> tuple[str, ...]:
    from ..regression.runner import WARM_IMPORTS

    return WARM_IMPORTS


def _import(names) -> None:
    import importlib

    for name in names:
        try:
            importlib.import_module(name)
        except Exception:  # noqa: BLE001 - the first model's check_model meets it again and reports it
            pass


def _run_all(files: list[Path], options, pool, most: int):
    """Each model's report, in the order of ``files``, printed as soon as it and those before it are done."""
    from ..regression.runner import ModelReport, check_model

    workers = min(len(files), most) if pool is not None else 1
    done: dict[int, ModelReport] = {}
    printed = [0]

    def finish(index: int, report: ModelReport) -> bool:
        """Keep the report, print those now complete in file order; whether it was interrupted."""
        done[index] = report
        while printed[0] in done:
            _print(done[printed[0]])
            printed[0] += 1
        return report.interrupted

    def in_order() -> list[ModelReport]:
        return [done[k] for k in sorted(done)]

    if workers <= 1:
        for index, path in enumerate(files):
            if finish(index, check_model(path, options)):
                break
        return in_order()
    return _run_parallel(files, options, pool, workers, done, finish)


def _run_parallel(files: list[Path], options, pool, workers: int, done: dict, finish) -> list:
    """The models in ``workers`` of the ``pool``'s processes, handed out by ``regression.schedule`` (drivers first)."""
    import signal
    from concurrent.futures import FIRST_COMPLETED, wait

    from ..regression.runner import ModelReport
    from ..regression.schedule import Dispatcher, jobs

    dispatcher = Dispatcher(jobs(files, options.integrator))
    running: dict = {}
    try:
        while dispatcher or running:
            while dispatcher and len(running) < workers:  # one model per free worker, chosen when it comes free
                job = dispatcher.next()
                running[pool.submit(_check_in_worker, files[job.index], options)] = job
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in sorted(finished, key=lambda f: running[f].index):
                job = running.pop(future)
                report = future.result()
                dispatcher.finished(job, report.error is None)
                if finish(job.index, report):
                    raise KeyboardInterrupt
    except KeyboardInterrupt:
        # Stop the runs under way (each keeps its rows and reports `interrupted`); drop the rest.
        for process in list(getattr(pool, "_processes", {}).values()):
            if process.is_alive():
                os.kill(process.pid, signal.SIGINT)
        pool.shutdown(wait=True, cancel_futures=True)
        for future, job in running.items():
            if future.done() and not future.cancelled() and future.exception() is None:
                done.setdefault(job.index, future.result())
        # The reports in file order up to the first model that was interrupted or did not finish.
        cut = next(k for k in range(len(files) + 1) if k == len(files) or k not in done or done[k].interrupted)
        if cut < len(files) and cut not in done:
            done[cut] = ModelReport(str(files[cut]), interrupted=True)
        return [done[k] for k in range(min(cut + 1, len(files)))]
    pool.shutdown()
    return [done[k] for k in sorted(done)]


def _worker_start(parent: int) -> None:
    """A worker's start: ignore Ctrl-C between models; end with the parent; import the rest of
    ``WARM_IMPORTS`` while the parent reads and orders the files."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _end_with(parent)
    _import(name for name in _warm_imports() if name.startswith(_AFTER_FORK))


def _end_with(parent: int) -> None:
    """Kill this worker when ``parent`` (the ``mechc check`` process) dies, however it dies: a parent killed
    outright (SIGKILL, the OOM killer) would otherwise leave its workers running the models it had handed
    out to the end (hours for a long run), then waiting for work forever. Nothing is lost: the results were
    the parent's to report. Linux only (``prctl(PR_SET_PDEATHSIG)``); elsewhere nothing changes."""
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL), 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except (AttributeError, OSError):  # not Linux
        return
    if os.getppid() != parent:  # the parent died before the request
        os.kill(os.getpid(), signal.SIGKILL)


def _check_in_worker(path: Path, options):
    """``check_model`` with Ctrl-C (SIGINT from the parent or the terminal) stopping its run."""
    import signal

    from ..regression.runner import check_model

    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return check_model(path, options)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _print(report) -> None:
    for warning in report.warnings:
        print(warning, file=sys.stderr)
    for result in report.results:
        status = "ok" if result.passed else "FAILED"
        print(f"{result.file}:{result.line}: {result.name}: {status}: {result.message}")
    for note in report.notes:
        print(f"{report.path}: note: {note}")
    sys.stdout.flush()
    if report.error is not None:
        print(report.error, file=sys.stderr)
        print(f"{report.path}: INVALID (see above)")


def _write_outputs(reports, junit, json_path, annotations, report_dir, seconds: float) -> None:
    from ..errors import MechcError
    from ..regression import reports as writers

    totals = writers.summary(reports)
    counted = writers.counted
    print(f"{counted(totals['checks'], 'check')} of {counted(totals['models'], 'model')}: {totals['passed']} passed, "
          f"{totals['failed']} failed, {counted(totals['invalid_models'], 'invalid model')} ({seconds:.1f} s)")  # fmt: skip
    if annotations == "github" or (annotations is None and os.environ.get("GITHUB_ACTIONS") == "true"):
        for line in writers.github_annotations(reports):
            print(line)
    try:
        if junit is not None:
            writers.write_junit(reports, junit)
        if json_path is not None:
            writers.write_json(reports, json_path)
        if report_dir is not None:
            from ..regression.review import write_review

            write_review(reports, report_dir)
    except MechcError as error:
        typer.echo(error.format() if hasattr(error, "format") else str(error), err=True)
        raise typer.Exit(EXIT_INVALID_MODEL) from None

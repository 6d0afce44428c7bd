"""Check one model file: compile, read its checks, simulate, evaluate, compare with its reference.

``check_model`` returns plain data (a :class:`ModelReport`), so that models can be checked
in worker processes and reported by the command line, JUnit/JSON writers and the pytest
plugin alike. It never raises for a model's own problems: an invalid model, a check that
names an unknown column or a missing reference is a report with ``error`` set (exit 2).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import MechcError
from .check import CheckResult


# What ``check_model`` imports on a warm cache (measured with ``-X importtime``): ``mechc check -j N``
# imports it once before forking its workers (pyarrow in each worker after the fork). Not numba: a warm
# run loads kernels and drivers without it; a model with something to compile imports it then.
WARM_IMPORTS = (
    "numpy",
    "mechc.pipeline",
    "mechc.summaries",
    "mechc.summaries.columns",
    "mechc.simulate",
    "mechc.simulate.integrators",
    "mechc.simulate.driver_module",
    "mechc.codegen.native",
    "mechc.codegen.native_loader",
    "mechc.cli.overrides",
    "mechc.regression.defaults",
    "mechc.regression.read",
    "mechc.regression.golden",
    "mechc.log.body_columns",
    "llvmlite.binding",
    "pyarrow.parquet",
)


@dataclass(frozen=True)
class RunOptions:
    """What the command line changes about the runs (``None``: the model's own setting)."""

    record: bool = False
    integrator: str | None = None
    max_steps: int | None = None
    assignments: tuple[str, ...] = ()
    step_options: tuple[tuple[str, float], ...] = ()  # (step, rtol, atol, max_step) where the integrator takes them
    exact: bool = False  # compare with the reference at zero tolerance (bit-identical)
    report_dir: str | None = None


@dataclass
class ModelReport:
    path: str
    name: str = ""
    results: list[CheckResult] = field(default_factory=list)
    error: str | None = None  # the model (or its checks, or its reference) is invalid: exit 2
    run_message: str = ""
    notes: list[str] = field(default_factory=list)
    warnings: tuple[str, ...] = ()
    seconds: dict[str, float] = field(default_factory=dict)
    interrupted: bool = False

    @property
    def passed(self) -> bool:
        return self.error is None and all(r.passed for r in self.results)


def check_model(path: str | Path, options: RunOptions = RunOptions()) -> ModelReport:
    """Check the model at ``path`` with ``options`` (see the module docstring)."""
    report = ModelReport(str(path))
    started, cpu = time.perf_counter(), time.process_time()
    try:
        _check(Path(path), options, report, started)
    except MechcError as error:
        report.error = error.format() if hasattr(error, "format") else str(error)
    except KeyboardInterrupt:
        report.interrupted = True
    report.seconds["total"] = time.perf_counter() - started
    report.seconds["cpu"] = time.process_time() - cpu  # this process's CPU time (a worker runs one model at a time)
    return report


def _check(path: Path, options: RunOptions, report: ModelReport, started: float) -> None:
    from ..pipeline import compile_model
    from ..summaries import RunData
    from . import golden
    from .defaults import default_checks
    from .read import read_checks

    compiled = compile_model(path)
    report.name, report.warnings = compiled.name, tuple(compiled.warnings)
    checks = read_checks(compiled)
    report.seconds["compile"] = time.perf_counter() - started
    run = _simulate(compiled, options, report)
    report.seconds["simulate"] = run.wall_time
    report.run_message = run.message
    if run.outcome.name == "interrupted":
        report.interrupted = True
        return
    data = RunData.from_trajectory(run, compiled.event_names, extra=_extra_columns(compiled, run, checks))
    file = str(path)
    results = [checks.outcome.evaluate(data, run.outcome.name, run.message, file)]
    names = tuple(compiled.state_names) + tuple(compiled.observed_names)
    results += default_checks(data, names, checks.power_bound, file, checks.line)
    results += [check.evaluate(data, file) for check in checks.checks]
    report.results = results
    reference = None
    try:
        if checks.golden is not None:  # a missing reference is an error (exit 2), after the other checks ran
            golden_results, reference = _golden(path, compiled, data, run, checks.golden, options, report, golden)
            report.results = results + golden_results
    finally:
        if options.report_dir is not None and not report.passed:
            _review(path, compiled, data, checks, reference, report, options)


def _simulate(compiled: Any, options: RunOptions, report: ModelReport):
    from dataclasses import asdict, fields

    from ..cli.overrides import parse_assignments, split_overrides
    from ..simulate import simulate
    from ..simulate.integrators import integrator_from_name, integrator_from_settings

    parameters, initial = split_overrides(compiled, parse_assignments(list(options.assignments)))
    integrator = integrator_from_settings(compiled.settings, options.integrator)
    accepted = {f.name for f in fields(integrator)}
    given = {k: v for k, v in options.step_options if v is not None}
    if set(given) - accepted:
        report.notes.append(f"{', '.join('--' + k.replace('_', '-') for k in sorted(set(given) - accepted))} "
                            f"does not apply to `{integrator.name}` and was not used")  # fmt: skip
    taken = {k: v for k, v in given.items() if k in accepted}
    if taken:
        integrator = integrator_from_name(integrator.name, **{**asdict(integrator), **taken})
    return simulate(compiled, parameters=parameters, initial_state=initial or None, integrator=integrator,
                    max_steps=options.max_steps)  # fmt: skip


def _extra_columns(compiled: Any, run: Any, checks: Any) -> dict:
    """``lambda_<c>`` aliases of the multipliers, and the body columns when a check or signal reads one."""
    from ..summaries.columns import columns_read, extra_columns

    wanted = columns_read(c.summary.quantity for c in checks.checks)
    wanted |= set(checks.golden.signals) if checks.golden is not None else set()
    return extra_columns(compiled, run, wanted)


def _golden(path, compiled, data, run, settings, options, report, golden) -> list[CheckResult]:
    from dataclasses import replace

    target = golden.golden_path(path)
    sections = golden.section_hashes(compiled.model.spec)
    if options.record:
        s = compiled.settings
        metadata = {
            "mechc_version": run.mechc_version,
            "model": compiled.name,
            "content_hash": golden.content_hash(sections),
            "sections": sections,
            "settings": {"duration": s.duration, "dt": s.dt, "golden_dt": settings.dt,
                         "integrator": repr(run.integrator), "max_steps": s.max_steps},  # fmt: skip
            "parameters": {k: float(v) for k, v in run.parameters.items()},
            "outcome": run.outcome.name,
            "end_time": float(run.outcome_time),
        }
        golden.record(target, data, settings, metadata)
        report.notes.append(f"recorded the reference run {target} ({target.stat().st_size} bytes)")
        return [], None
    reference = golden.load(target, compiled.model, str(path))
    changed = golden.changed_sections(reference, sections)
    if changed:
        report.notes.append(f"the reference {target} was recorded for a different model content "
                            f"(sections changed: {', '.join(changed)})")  # fmt: skip
    if options.exact:
        settings = replace(settings, rtol=0.0, atol=0.0, time_tolerance=0.0)
    results = golden.compare(reference, data, settings, file=str(path), path=target, model=compiled.model,
                             model_path=str(path))  # fmt: skip
    return results, reference


def _review(path, compiled, data, checks, reference, report, options) -> None:
    from .review import write_review_recording

    target = Path(options.report_dir) / f"{Path(path).stem}.rrd"
    signals = checks.golden.signals if checks.golden is not None and reference is not None else compiled.state_names
    failed = [r for r in report.results if not r.passed]
    write_review_recording(target, compiled.name, data, tuple(signals), reference, checks.golden, failed)
    report.notes.append(f"review recording {target}")

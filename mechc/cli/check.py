"""``mechc check FILE...``: what CI runs — validate, derive, compile and simulate every model."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError
from ._report import EXIT_INVALID_MODEL, EXIT_RUN_FAILED, print_warnings
from ._signals import interrupted_exit_code


def check(
    files: Annotated[list[Path], typer.Argument(help="Model files to check.", show_default=False)],
) -> None:
    """Validate, derive, compile and simulate each model with its own settings.

    Prints one line per model (outcome, energy drift, power-balance residual).
    Exit 0 when every run ends as asked, 1 when a run ends early, 2 when a model is invalid,
    130 when interrupted by Ctrl-C (143 by SIGTERM).
    """
    import numpy as np

    from ..pipeline import compile_model
    from ..simulate import simulate

    invalid = failed = 0
    for path in files:
        try:
            compiled = compile_model(path)
            print_warnings(compiled.warnings)
            run = simulate(compiled)
        except MechcError as error:
            invalid += 1
            typer.echo(error.format() if hasattr(error, "format") else str(error), err=True)
            continue
        except KeyboardInterrupt:
            typer.echo(f"{path}: interrupted; the remaining models were not checked", err=True)
            raise typer.Exit(interrupted_exit_code()) from None
        if run.outcome.name == "interrupted":
            typer.echo(f"{path}: {run.message}; the remaining models were not checked", err=True)
            raise typer.Exit(interrupted_exit_code())
        H, residual = run.column("H"), run.column("power_residual")
        drift = float(np.nanmax(np.abs(H - H[0]))) if len(H) else float("nan")
        worst = float(np.nanmax(np.abs(residual))) if len(residual) else float("nan")
        status = "ok" if run.outcome.ok else "FAILED"
        failed += not run.outcome.ok
        typer.echo(f"{path}: {status}: {run.message}; H drift {drift:.3g}, max |power residual| {worst:.3g}")
    if invalid:
        raise typer.Exit(EXIT_INVALID_MODEL)
    if failed:
        raise typer.Exit(EXIT_RUN_FAILED)

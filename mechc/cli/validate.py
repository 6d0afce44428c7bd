"""``mechc validate FILE...``: check model files without deriving anything."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError
from ._report import EXIT_INVALID_MODEL


def validate(
    files: Annotated[list[Path], typer.Argument(help="Model files to check.", show_default=False)],
) -> None:
    """Validate model files: syntax, schema, names and expressions. Exit 0 if all are valid, 2 otherwise."""
    from ..pipeline import load_model

    invalid = 0
    for path in files:
        try:
            load_model(path)
        except MechcError as error:
            invalid += 1
            typer.echo(error.format() if hasattr(error, "format") else str(error), err=True)
        else:
            typer.echo(f"{path}: valid")
    if invalid:
        typer.echo(f"{invalid} of {len(files)} model file(s) invalid", err=True)
        raise typer.Exit(EXIT_INVALID_MODEL)

"""``mechc schema``: write the JSON Schema of the model format."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError, OutputError
from ._report import fail


def schema(
    directory: Annotated[Path, typer.Option("--out-dir", help="Folder to write mechc-model-v1.json into.")] = Path(
        "schemas"
    ),
) -> None:
    """Write the JSON Schema of the model format (gives editors completion and checking)."""
    from ..log.atomic import atomic_output
    from ..schema.json_schema import SCHEMA_FILE_NAME, schema_text

    path = directory / SCHEMA_FILE_NAME
    try:
        directory.mkdir(parents=True, exist_ok=True)
        # As every output: a regular file is replaced atomically, a link or a directory refused.
        with atomic_output(path, "w", encoding="utf-8", newline="\n") as file:
            file.write(schema_text())
    except MechcError as error:
        raise fail(error) from None
    except OSError as error:  # the folder could not be made
        raise fail(OutputError(f"cannot write into `{directory}`: {error.strerror or error}")) from None
    typer.echo(f"wrote {path}")

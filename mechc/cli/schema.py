"""``mechc schema``: write the JSON Schema of the model format."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def schema(
    directory: Annotated[Path, typer.Option("--out-dir", help="Folder to write mechc-model-v1.json into.")] = Path(
        "schemas"
    ),
) -> None:
    """Write the JSON Schema of the model format (gives editors completion and checking)."""
    from ..schema.json_schema import write_json_schema

    path = write_json_schema(directory)
    typer.echo(f"wrote {path}")

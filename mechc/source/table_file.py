"""Read a CSV table that a model names (``tables: {name: {file: ...}}``), confined to the model's folder.

The file name is relative to the model file's directory and must stay inside it: no absolute
path, no ``..`` step, and no symbolic link whose target leaves that directory (checked on the
real path). The bytes are then read by ``model_file.read_model_file`` (regular files only, size
bounded before reading), decoded as UTF-8 and split into rows of cells with the position of
each cell kept, so that a bad value is reported at its line and column of the CSV file.
"""

from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from ..errors import Diagnostic, ModelError, SourceSpan
from .model_file import read_model_file


@dataclass(frozen=True)
class CsvCell:
    text: str
    span: SourceSpan


def table_path(model_file: str, name: str) -> tuple[Path, str]:
    """(the path to read, the reason it is refused or "") of the CSV ``name`` beside ``model_file``."""
    if model_file.startswith("<"):
        return Path(), "a model read from text has no folder to read a table file from"
    relative = PurePosixPath(name.replace("\\", "/"))
    if relative.is_absolute() or os.path.isabs(name) or not relative.parts:
        return Path(), "the file must be given relative to the model's folder"
    if ".." in relative.parts:
        return Path(), "the file must lie inside the model's folder (no `..`)"
    folder = Path(model_file).parent
    path = folder / Path(*relative.parts)
    real, real_folder = os.path.realpath(path), os.path.realpath(folder)
    if not (real == real_folder or real.startswith(real_folder.rstrip(os.sep) + os.sep)):
        return Path(), f"it resolves through a symbolic link to `{real}`, outside the model's folder"
    return path, ""


def read_csv_cells(path: Path) -> list[list[CsvCell]]:
    """The non-empty rows of the CSV file at ``path``, each cell with its span (``ModelError`` if unreadable)."""
    raw = read_model_file(path)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise ModelError(Diagnostic(f"the table file is not valid UTF-8 (byte {error.start})",
                                    SourceSpan(str(path), line, 1), "save the CSV file as UTF-8")) from None  # fmt: skip
    rows: list[list[CsvCell]] = []
    lines = text.splitlines()
    try:
        for number, line in enumerate(lines, start=1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            (fields,) = list(csv.reader(io.StringIO(line))) or [[]]
            cells, column = [], 0
            for field in fields:
                at = line.find(field, column) if field else column
                at = column if at < 0 else at
                cells.append(CsvCell(field.strip(), SourceSpan(str(path), number, at + 1, max(1, len(field)), line)))
                column = at + len(field) + 1
            rows.append(cells)
    except csv.Error as error:
        raise ModelError(Diagnostic(f"the table file is not CSV: {error}", SourceSpan(str(path), 1, 1),
                                    "write one row of comma-separated numbers per line")) from None  # fmt: skip
    return rows

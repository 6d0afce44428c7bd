"""The JSON Schema of the model format, for editor completion and checking.

A model file that starts with
``# yaml-language-server: $schema=../schemas/mechc-model-v1.json`` gets field
completion and the field descriptions as hover text in editors that use the
YAML language server.  ``schemas/mechc-model-v1.json`` is generated from the
pydantic models by ``mechc schema``; a test keeps the committed file fresh.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

from .model import FORMAT_VERSION, ModelSpec

SCHEMA_FILE_NAME = f"mechc-model-v{FORMAT_VERSION}.json"
SCHEMA_ID = f"urn:mechc:schema:model:v{FORMAT_VERSION}"
DRAFT = "https://json-schema.org/draft/2020-12/schema"


def model_json_schema() -> dict[str, Any]:
    """Pydantic's JSON Schema of ``ModelSpec`` with ``$schema``, ``$id`` and a title."""
    schema = ModelSpec.model_json_schema()
    return {
        "$schema": DRAFT,
        "$id": SCHEMA_ID,
        **schema,
        "title": f"mechc model (format version {FORMAT_VERSION})",
    }


def schema_text() -> str:
    """The schema as written to disk: sorted keys, 2-space indent, trailing newline."""
    return json.dumps(model_json_schema(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def write_json_schema(directory: str | Path) -> Path:
    """Write ``directory/mechc-model-v1.json`` atomically; returns its path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / SCHEMA_FILE_NAME
    handle, temporary = tempfile.mkstemp(prefix=f".{SCHEMA_FILE_NAME}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="\n") as file:
            file.write(schema_text())
        os.chmod(temporary, 0o644)  # mkstemp makes it private; this is a shared, committed file
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path

"""The state vector and invariant rows known at validation (mechc/schema/state_vector.py) are the compiled ones."""

from __future__ import annotations

from pathlib import Path

import pytest

from mechc.schema import validate
from mechc.schema.state_vector import invariant_rows, state_names
from mechc.source import load_source

MODELS = sorted((Path(__file__).parent.parent / "models").glob("*.yaml"))


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.stem)
def test_validation_knows_the_compiled_state_names_and_invariant_rows(path, compiled_models):
    model = validate(load_source(path))
    compiled = compiled_models(path.stem)
    assert state_names(model) == tuple(compiled.state_names)
    module = compiled.module
    rows = tuple(f"position:{n}" for n in getattr(module, "POSITION_ROW_NAMES", ()))
    rows += tuple(f"velocity:{n}" for n in getattr(module, "VELOCITY_ROW_NAMES", ()))
    assert invariant_rows(model) == rows

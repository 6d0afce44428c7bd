"""The committed JSON Schema (schemas/mechc-model-v1.json) is fresh and usable."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mechc.schema.json_schema import SCHEMA_FILE_NAME, model_json_schema, schema_text, write_json_schema
from mechc.source import load_source

ROOT = Path(__file__).parent.parent
COMMITTED = ROOT / "schemas" / SCHEMA_FILE_NAME


def test_committed_schema_is_fresh():
    assert COMMITTED.exists(), "schemas/ is stale: run `mechc schema`"
    assert COMMITTED.read_text(encoding="utf-8") == schema_text(), "schemas/ is stale: run `mechc schema`"


def test_schema_is_json_with_the_model_fields():
    schema = json.loads(COMMITTED.read_text(encoding="utf-8"))
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["$id"] and schema["title"]
    assert schema["additionalProperties"] is False
    # `coordinates` and `lagrangian` are checked by the cross-reference pass: a port-Hamiltonian
    # model has states instead; `hamiltonian` or `bodies` replace `lagrangian`.
    assert set(schema["required"]) == {"mechc", "name", "simulate"}
    assert set(schema["properties"]) == {
        "mechc", "name", "description", "parameters", "coordinates", "definitions",
        "lagrangian", "forces", "inputs", "outputs", "simulate",
        "formulation", "hamiltonian", "port_hamiltonian", "controller", "constraints",
        "bodies", "gravity", "points", "loads", "checks", "sweep", "tables", "navigation", "vehicle", "trim",
    }  # fmt: skip
    assert schema["properties"]["mechc"]["const"] == 1


def test_every_field_has_a_description():
    schema = model_json_schema()
    models = [schema, *schema["$defs"].values()]
    for model in models:
        for name, field in model["properties"].items():
            assert field.get("description"), f"{model['title']}.{name} has no description"


def test_write_is_atomic_and_deterministic(tmp_path):
    path = write_json_schema(tmp_path / "schemas")
    assert path.name == SCHEMA_FILE_NAME
    first = path.read_bytes()
    assert first.endswith(b"}\n") and b"\r" not in first
    write_json_schema(tmp_path / "schemas")
    assert path.read_bytes() == first
    assert [p.name for p in path.parent.iterdir()] == [SCHEMA_FILE_NAME]  # no temporary left behind


@pytest.mark.parametrize("path", sorted((ROOT / "models").glob("*.yaml")), ids=lambda p: p.stem)
def test_example_models_match_the_schema(path):
    jsonschema = pytest.importorskip("jsonschema")  # not a dependency; checked where installed
    schema = json.loads(COMMITTED.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(schema).validate(load_source(path).data)


def test_schema_refuses_a_misspelt_field():
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(COMMITTED.read_text(encoding="utf-8"))
    data = load_source(ROOT / "tests" / "bad_models" / "01_typo_in_simulate_field.yaml").data
    assert not jsonschema.Draft202012Validator(schema).is_valid(data)

"""One list of integrators: the schema, the JSON Schema, the CLI help, the classes and the drivers agree."""

from __future__ import annotations

import json
import re
import typing
from dataclasses import fields
from pathlib import Path

from typer.testing import CliRunner

from mechc.cli import app
from mechc.schema.integrators import INTEGRATORS, NAMES
from mechc.schema.json_schema import SCHEMA_FILE_NAME
from mechc.schema.simulate_spec import SimulateSpec
from mechc.schema.valid_model import SimulationSettings
from mechc.simulate.integrators.names import registered_integrators

ROOT = Path(__file__).resolve().parent.parent


def test_schema_fields_allow_exactly_the_registered_names():
    assert typing.get_args(SimulateSpec.model_fields["integrator"].annotation) == NAMES
    assert typing.get_args(typing.get_type_hints(SimulationSettings)["integrator"]) == NAMES


def test_committed_json_schema_lists_the_registered_names():
    schema = json.loads((ROOT / "schemas" / SCHEMA_FILE_NAME).read_text(encoding="utf-8"))
    field = schema["$defs"]["SimulateSpec"]["properties"]["integrator"]
    assert tuple(field["enum"]) == NAMES
    assert all(f"`{name}`" in field["description"] for name in NAMES)


def test_cli_help_names_every_integrator():
    result = CliRunner().invoke(app, ["simulate", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0
    assert all(re.search(rf"\b{name}\b", result.output) for name in NAMES)


def test_integrator_classes_match_the_registry_and_take_its_settings():
    classes = registered_integrators()
    assert tuple(cls.name for cls in classes) == NAMES
    for entry, cls in zip(INTEGRATORS, classes):
        assert set(entry.settings) <= {f.name for f in fields(cls)}, entry.name


def test_every_integrator_has_its_driver_in_the_driver_module():
    from mechc.simulate.driver_module import driver_module_source

    source = driver_module_source()
    for cls in registered_integrators():
        assert re.search(rf"^def {cls.DRIVER}_c\(words, numbers\):", source, re.M), cls.DRIVER


def test_readme_integrator_table_lists_the_registered_names():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    table = text.split("### Integrators", 1)[1].split("\n\n", 2)[1]
    assert tuple(re.findall(r"^\| `(\w+)` \|", table, re.M)) == NAMES

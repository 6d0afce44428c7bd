"""The catalogue of bad models: each file states the error it must produce.

Every ``tests/bad_models/NN_name.yaml`` is a small model with one thing wrong
and a header::

    # expect: 14:27: unknown name `thta`
    # hint: did you mean `theta`?          (optional)
    # stage: validate                      (optional; the default)

``validate`` files are checked by validation alone; ``derive`` files pass
validation and are refused by the physical checks of derivation (mass matrix,
kinetic energy), through ``compile_model``; ``check`` files compile and are refused
by reading their ``checks:`` against the compiled columns (``mechc check``), ``sweep`` files by
reading their ``sweep.summaries`` against them (``mechc sweep``); ``trim`` files are refused
by ``mechc trim`` and ``equilibrium`` files by ``mechc linearize --equilibrium``. Every file also exits with code 2,
without a traceback, from the command line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pytest

from mechc.errors import ModelError, printable
from mechc.schema import validate
from mechc.source import load_source, load_source_text

CATALOGUE = Path(__file__).parent / "bad_models"
_EXPECT = re.compile(r"#\s*expect:\s*(\d+):(\d+):\s*(.+?)\s*$")
_HINT = re.compile(r"#\s*hint:\s*(.+?)\s*$")
_STAGE = re.compile(r"#\s*stage:\s*(\w+)\s*$")


@dataclass(frozen=True)
class Expectation:
    line: int
    column: int
    message: str
    hint: str | None
    stage: str


def read_expectation(path: Path) -> Expectation:
    """The header comments of a catalogue file."""
    found: dict = {"hint": None, "stage": "validate"}
    for text in path.read_text(encoding="utf-8").splitlines():
        if not text.startswith("#"):
            break
        if match := _EXPECT.match(text):
            found.update(line=int(match[1]), column=int(match[2]), message=match[3])
        elif match := _HINT.match(text):
            found["hint"] = match[1]
        elif match := _STAGE.match(text):
            found["stage"] = match[1]
    assert "line" in found, f"{path.name}: no `# expect: line:col: message` header"
    return Expectation(**found)


def test_the_catalogue_is_large_and_well_named():
    files = sorted(CATALOGUE.glob("*.yaml"))
    assert len(files) >= 30
    for path in files:
        assert re.fullmatch(r"\d{2,3}_[a-z0-9_]+\.yaml", path.name), path.name
    numbers = [path.name.split("_", 1)[0] for path in files]
    assert len(numbers) == len(set(numbers)), "two catalogue files share a number"


def _refuse(path: Path, stage: str) -> None:
    if stage == "validate":
        validate(load_source(path))
    elif stage == "derive":
        from mechc.pipeline import compile_model

        validate(load_source(path))  # a derive-stage file must be valid for validation
        compile_model(path)
    elif stage == "check":
        from mechc.pipeline import compile_model
        from mechc.regression.read import read_checks

        read_checks(compile_model(path))
    elif stage == "sweep":  # the model's `sweep.summaries`, read against the compiled columns by `mechc sweep`
        from mechc.pipeline import compile_model
        from mechc.sweep.api import _model_summaries
        from mechc.sweep.summaries import summary_function

        compiled = compile_model(path)
        summary_function(compiled, _model_summaries(compiled))
    elif stage in ("trim", "equilibrium"):  # refused by `mechc trim` / `mechc linearize --equilibrium`
        from mechc.linearize import linearize, trim
        from mechc.pipeline import compile_model

        compiled = compile_model(path)
        trim(compiled) if stage == "trim" else linearize(compiled, equilibrium=1e-9)
    else:  # pragma: no cover - a typo in a header
        raise AssertionError(f"{path.name}: unknown stage {stage!r}")


@pytest.mark.parametrize("path", sorted(CATALOGUE.glob("*.yaml")), ids=lambda path: path.stem)
def test_bad_model_is_reported_where_its_header_says(path: Path):
    expected = read_expectation(path)
    with pytest.raises(ModelError) as raised:
        _refuse(path, expected.stage)
    error = raised.value
    where = [(d.span.line, d.span.column) if d.span else None for d in error.diagnostics]
    matching = [
        d
        for d in error.diagnostics
        if d.span and (d.span.line, d.span.column) == (expected.line, expected.column) and expected.message in d.message
    ]
    assert matching, f"expected {expected.line}:{expected.column}: {expected.message!r}; got\n{error.format()}\n{where}"
    diagnostic = matching[0]
    if expected.hint is not None:
        assert diagnostic.hint and expected.hint in diagnostic.hint, f"hint {diagnostic.hint!r}"
    text = diagnostic.format()
    assert text.startswith(f"{path}:{expected.line}:{expected.column}: error:")
    source_line, caret_line = text.splitlines()[1:3]
    shown_file = "".join(printable(c) for c in path.read_text(encoding="utf-8"))  # as messages escape it
    shown_line = source_line.strip().strip("…")  # a long line is shown cut around the column
    assert shown_line and shown_line in shown_file
    assert set(caret_line.strip()) == {"^"}
    assert caret_line.index("^") == len("    ") + expected.column - 1

    from typer.testing import CliRunner

    from mechc.cli import app

    command = {"validate": ["validate"], "trim": ["trim"], "equilibrium": ["linearize", "--equilibrium"],
               "sweep": ["sweep"]}.get(expected.stage, ["check"])
    result = CliRunner().invoke(app, [command[0], str(path), *command[1:]])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output and f"{path}:{expected.line}:{expected.column}:" in result.output


def test_every_error_of_a_file_is_reported_in_file_order():
    text = """\
mechc: 1
name: three_errors
parameters:
  m: 1.0
  sin: 2.0
coordinates:
  x: {initial: 0.0}
lagrangian:
  kinetic: 0.5*m*x_dot**2
  potential: 0.5*k*x**2
simulate:
  duration: 1.0
  dt: 0.1
  integrator: euler
"""
    with pytest.raises(ModelError) as raised:
        validate(load_source_text(text, file="three.yaml"))
    found = [(d.span.line, d.span.column, d.message) for d in raised.value.diagnostics]
    assert [(line, column) for line, column, _ in found] == [(5, 3), (10, 18), (14, 15)]
    assert "`sin` is the function" in found[0][2]
    assert "unknown name `k`" in found[1][2]
    assert "unknown integrator `euler`" in found[2][2]
    assert raised.value.format().count(": error: ") == 3

"""Turn PyYAML's syntax errors into located diagnostics with a hint where one helps."""

from __future__ import annotations

import yaml

from ..errors import Diagnostic, SourceSpan

_HINTS = (
    ("'\\t'", "indent with spaces: YAML does not allow tabs for indentation"),
    ("mapping values are not allowed", "quote the value if it contains `: `, or check the indentation"),
    ("could not find expected ':'", "write `key: value`, or quote a value that spans lines"),
    ("did not find expected key", "check the indentation of this line against the lines above"),
    ("found character '`'", "quote the value: a backtick cannot start a YAML value"),
    ("found character '@'", "quote the value: `@` cannot start a YAML value"),
    ("found unexpected end of stream", "close the quote opened here"),
    ("expected a single document", "a model file holds one document: remove the `---` line"),
    ("found undefined tag handle", "remove the tag; a model holds only plain values"),
    ("control character", "remove it; a model file is plain UTF-8 text"),
)


def diagnostic_from_yaml_error(error: yaml.YAMLError, file: str, lines: tuple[str, ...]) -> Diagnostic:
    """The YAML problem at its mark, e.g. ``invalid YAML: mapping values are not allowed here``."""
    if isinstance(error, yaml.reader.ReaderError):
        line, column = _position(lines, error.position)
        message = f"control character {_describe_character(error.character)} is not allowed in a model file"
    elif isinstance(error, yaml.MarkedYAMLError):
        mark = error.problem_mark or error.context_mark
        if mark and error.context_mark and not _line(lines, mark.line).strip():
            mark = error.context_mark  # "got '<stream end>'": show where the open construct began
        line, column = (mark.line, mark.column) if mark else (0, 0)
        problem = error.problem or error.context or "invalid YAML"
        if error.context and error.problem and error.problem.startswith("but "):
            problem = f"{error.context}, {error.problem}"
        message = f"invalid YAML: {problem}"
    else:
        line, column, message = 0, 0, f"invalid YAML: {error}"
    line = min(line, max(0, len(lines) - 1))
    text = lines[line] if lines else ""
    hint = _hint(message)
    context = getattr(error, "context", None) or ""
    if context.startswith("while parsing a flow") and error.context_mark is not None:
        opened = error.context_mark
        bracket = _line(lines, opened.line)[opened.column : opened.column + 1] or "bracket"
        if opened.line != line:
            hint = f"the `{bracket}` opened on line {opened.line + 1} is not closed"
        else:
            hint = f"close the `{bracket}` opened at column {opened.column + 1}"
    return Diagnostic(message, SourceSpan(file, line + 1, column + 1, 1, text), hint)


def _line(lines: tuple[str, ...], number: int) -> str:
    return lines[number] if 0 <= number < len(lines) else ""


def _hint(message: str) -> str | None:
    for fragment, hint in _HINTS:
        if fragment in message:
            return hint
    return None


def _position(lines: tuple[str, ...], index: int) -> tuple[int, int]:
    for number, line in enumerate(lines):
        if index <= len(line):
            return number, index
        index -= len(line) + 1
    return max(0, len(lines) - 1), 0


def _describe_character(character) -> str:
    code = character if isinstance(character, int) else ord(character)
    return f"U+{code:04X}"

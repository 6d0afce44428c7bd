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
    if "expected <block end>" in message:
        message, hint = _misindented(lines, line, getattr(error, "problem", "") or "")
    context = getattr(error, "context", None) or ""
    if context.startswith("while parsing a flow") and error.context_mark is not None:
        opened = error.context_mark
        bracket = _line(lines, opened.line)[opened.column : opened.column + 1] or "bracket"
        if opened.line != line:
            hint = f"the `{bracket}` opened on line {opened.line + 1} is not closed"
        else:
            hint = f"close the `{bracket}` opened at column {opened.column + 1}"
    return Diagnostic(message, SourceSpan(file, line + 1, column + 1, 1, text), hint)


def _misindented(lines: tuple[str, ...], line: int, problem: str) -> tuple[str, str]:
    """PyYAML's "expected <block end>, but found ...": a line whose indentation fits no open block.

    The blocks still open at ``line`` are the indentations met going up from it, each
    shallower than the last; a new key must sit at one of them.
    """
    if "'-'" in problem:
        return ("invalid YAML: a list item `-` cannot stand among the keys of a mapping",
                "put the list under a key of its own (`key:`, then `- item` lines indented below it), "
                "or remove the `-`")  # fmt: skip
    column = _indentation(lines[line]) if 0 <= line < len(lines) else 0
    levels: list[tuple[int, int]] = []  # (indentation, line) of each enclosing block, innermost first
    for number in range(line - 1, -1, -1):
        above = lines[number]
        if not above.strip() or above.lstrip().startswith("#"):
            continue
        indent = _indentation(above)
        if not levels or indent < levels[-1][0]:
            levels.append((indent, number))
    message = f"invalid YAML: the indentation of this line ({_spaces(column)}) matches no level above it"
    choices = [min(((i, n) for i, n in levels if i < column), default=None, key=lambda level: column - level[0]),
               min(((i, n) for i, n in levels if i > column), default=None, key=lambda level: level[0] - column)]
    options = [f"by {_spaces(indent)} like `{_lead(lines[number])}` (line {number + 1})"
               for indent, number in filter(None, choices)]  # fmt: skip
    hint = "indent it " + " or ".join(options) if options else "indent it like the other keys of its section"
    return message, hint + "; YAML nests by indentation"


def _indentation(text: str) -> int:
    return len(text) - len(text.lstrip(" "))


def _spaces(count: int) -> str:
    return f"{count} space" + ("" if count == 1 else "s")


def _lead(text: str) -> str:
    """The start of a line as a message quotes it: its key, or its first 30 characters."""
    stripped = text.strip()
    key = stripped.split(":", 1)[0] + ":" if ":" in stripped else stripped
    return key if len(key) <= 30 else key[:27] + "..."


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

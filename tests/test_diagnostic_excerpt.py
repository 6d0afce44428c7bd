"""Diagnostic.format shows a bounded, escaped excerpt of the source line (mechc/errors.py).

Whatever a model file holds, a message never echoes more than ``EXCERPT_WIDTH``
characters of a line (plus two ``…``), never a control character, and its caret
stays under the character the message is about.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mechc.errors import EXCERPT_WIDTH, Diagnostic, ModelError, SourceSpan, excerpt
from mechc.source import load_source_text


def _shown(diagnostic: Diagnostic) -> tuple[str, str]:
    lines = diagnostic.format().splitlines()
    return lines[1][4:], lines[2][4:]


def test_a_long_line_is_cut_around_the_column():
    line = "x" * 5000 + "BAD" + "y" * 5000
    text, caret = _shown(Diagnostic("bad", SourceSpan("m.yaml", 1, 5001, 3, line)))
    assert len(text) <= EXCERPT_WIDTH + 2 and text.startswith("…") and text.endswith("…")
    assert text[caret.index("^") : caret.index("^") + 3] == "BAD" and caret.strip() == "^^^"


def test_control_characters_are_escaped_and_the_caret_follows():
    line = "a\x00b\x1b[2Jc\u202ed\te"
    text, caret = _shown(Diagnostic("bad", SourceSpan("m.yaml", 1, 10, 1, line)))  # the `d`
    assert text == "a\\x00b\\x1b[2Jc\\u202ed\\te"
    assert text[caret.index("^")] == "d"


def test_message_hint_and_file_name_are_escaped_and_bounded():
    diagnostic = Diagnostic("unknown name `\x1b]0;pwned\x07`" + "z" * 10_000, None, "hint\x1b[31m")
    formatted = diagnostic.format()
    assert "\x1b" not in formatted and "\x07" not in formatted
    assert len(formatted) < 2 * 2000 + 100
    assert "\x1b" not in Diagnostic("m", SourceSpan("\x1b[2J.yaml", 1, 1, 1, "x")).format()


def test_a_file_of_one_huge_line_of_control_characters_gives_a_short_message():
    text = "mechc: 1\nname: " + "\x01" * 1_000_000
    with pytest.raises(ModelError) as raised:
        load_source_text(text, file="blob.yaml")
    formatted = raised.value.format()
    assert len(formatted) < 2000 and "\x01" not in formatted


# Generation speed depends on the machine's load (CI shares its cores), not on the code under test.
@settings(suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(
    line=st.text(max_size=600),
    column=st.integers(min_value=1, max_value=700),
    length=st.integers(min_value=1, max_value=900),
)
def test_every_excerpt_is_bounded_printable_and_places_its_caret(line, column, length):
    text, start, width = excerpt(line, column, length)
    assert len(text) <= EXCERPT_WIDTH + 2
    assert all(c.isprintable() for c in text)
    assert 0 <= start <= len(text) and width >= 1
    if column <= len(line) and line[column - 1].isprintable() and line[column - 1] != "\\":
        assert text[start] == line[column - 1]

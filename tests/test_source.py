"""Stage 1: YAML with line numbers (mechc.source)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mechc.errors import ModelError
from mechc.source import load_source, load_source_text

TEXT = """\
# a comment
mechc: 1
parameters:
  m: 1.0
  l: {value: 2.0, unit: m}
on: true
tolerances: [1e-8, 1E6, 1.0e+3, 2.5e4, .5e-2, 7]
lagrangian:
  kinetic: 0.5*m*x_dot**2
  quoted: "a + bb"
  single: 'it''s cc'
  literal: |
    0.5*m
      + dd
  folded: >
    m*g*
    ee
  plain: first
    second ff
"""


@pytest.fixture
def document():
    return load_source_text(TEXT, file="model.yaml")


def test_data_is_plain_python(document):
    assert document.data["mechc"] == 1
    assert document.data["parameters"] == {"m": 1.0, "l": {"value": 2.0, "unit": "m"}}
    assert document.data["lagrangian"]["literal"] == "0.5*m\n  + dd\n"
    assert document.data["lagrangian"]["folded"] == "m*g* ee\n"


def test_keys_stay_text_and_values_follow_yaml(document):
    assert "on" in document.data  # a key is its source text, never the boolean
    assert document.data["on"] is True


def test_exponent_floats_are_floats(document):
    assert document.data["tolerances"] == [1e-8, 1e6, 1e3, 2.5e4, 0.005, 7]
    assert all(isinstance(value, float) for value in document.data["tolerances"][:5])
    assert isinstance(document.data["tolerances"][5], int)


def test_value_and_key_spans(document):
    span = document.span(("parameters", "l", "unit"))
    assert (span.line, span.column, span.length) == (5, 25, 1)
    assert span.line_text == "  l: {value: 2.0, unit: m}"
    key = document.key_span(("parameters", "m"))
    assert (key.line, key.column, key.length) == (4, 3, 1)
    assert document.span(("mechc",)).file == "model.yaml"


def test_missing_loc_falls_back_to_deepest_parent(document):
    assert document.span(("parameters", "l", "nope", 3)) == document.span(("parameters", "l"))
    assert document.span(("absent",)).line == 2  # the top-level mapping starts at `mechc`


def test_list_items_have_spans(document):
    span = document.span(("tolerances", 2))
    assert (span.line, span.column, span.length) == (7, 25, 6)
    assert document.key_span(("tolerances", 2)) == span


@pytest.mark.parametrize(
    "key, word, line, column",
    [
        ("kinetic", "x_dot", 9, 18),
        ("quoted", "bb", 10, 16),  # after the opening quote
        ("single", "cc", 11, 18),  # after the quote and the doubled ''
        ("literal", "dd", 14, 9),  # block scalar: the text starts on the next line
        ("folded", "ee", 17, 5),
        ("plain", "ff", 19, 12),  # a multi-line plain scalar
    ],
)
def test_text_span_inside_scalars(document, key, word, line, column):
    value = document.data["lagrangian"][key]
    span = document.text_span(("lagrangian", key), value.index(word), len(word))
    assert (span.line, span.column, span.length) == (line, column, len(word))
    assert span.line_text[column - 1 : column - 1 + len(word)] == word


def test_text_span_with_escapes():
    document = load_source_text('a: "\\t\\u00e9 + zz"\n')
    value = document.data["a"]
    span = document.text_span(("a",), value.index("zz"), 2)
    assert span.line_text[span.column - 1 : span.column + 1] == "zz"


def test_duplicate_keys_are_errors_at_the_second_key():
    with pytest.raises(ModelError) as raised:
        load_source_text("a: 1\nb:\n  c: 1\n  c: 2\na: 3\n", file="dup.yaml")
    first, second = raised.value.diagnostics
    assert (first.span.line, first.span.column) == (4, 3)
    assert "duplicate key `c` (first defined on line 3)" in first.message
    assert (second.span.line, second.span.column) == (5, 1)
    assert "first defined on line 1" in second.message


def test_aliases_are_refused():
    billion_laughs = 'a: &a ["lol", "lol"]\nb: &b [*a, *a]\nc: [*b, *b]\n'
    with pytest.raises(ModelError) as raised:
        load_source_text(billion_laughs)
    (diagnostic,) = raised.value.diagnostics
    assert "aliases are not allowed" in diagnostic.message
    assert (diagnostic.span.line, diagnostic.span.column) == (2, 8)


@pytest.mark.parametrize(
    "text, message",
    [
        ("- 1\n- 2\n", "top level of a model must be a mapping"),
        ("", "the model file is empty"),
        ("# only a comment\n", "the model file is empty"),
        ("? [a]\n: 1\n", "a key must be a name, not a list"),
        ("a: !!python/object/apply:os.system [ls]\n", "the YAML tag `!!python/object/apply:os.system`"),
        ("a: !custom 1\n", "the YAML tag `!custom`"),
        ("a: !!binary aGVsbG8=\n", "the YAML tag `!!binary`"),
        ("a: !!int abc\n", "`abc` is not a valid !!int"),
        ("a: b: c\n", "invalid YAML: mapping values are not allowed here"),
        ("a:\n\tb: 1\n", "invalid YAML: found character '\\t'"),
        ("a: 1\n---\nb: 2\n", "expected a single document"),
        ('a: "open\n', "invalid YAML"),
        ("a: \x07\n", "control character U+0007"),
        ("a: " + "[" * 5000 + "\n", "nested too deeply"),
        ("a: " + "[" * 60 + "]" * 60 + "\n", "nested more than 50 levels deep"),
        ("a: 1\n" * 500_000, "the limit is 2000000"),
    ],
)
def test_bad_yaml_is_a_model_error(text, message):
    with pytest.raises(ModelError) as raised:
        load_source_text(text, file="bad.yaml")
    assert message in raised.value.diagnostics[0].message
    assert raised.value.format().startswith("bad.yaml:")


@pytest.mark.parametrize(
    "value, read",
    [
        ("0x1F", 31),  # YAML 1.1 and 1.2 agree
        ("0o17", 15),  # YAML 1.2 core octal (text in YAML 1.1, which no one means)
        ("09", 9),
        ("1e5", 1e5),
        ("-1.5E-3", -1.5e-3),
        ("5.", 5.0),
        ("TRUE", True),
        ("~", None),
        ("y", "y"),  # a coordinate's name, never a boolean
        ("'010'", "010"),  # quoted: text
        ("!!str 1:30", "1:30"),  # an explicit tag is not reinterpreted
    ],
)
def test_numbers_and_booleans_follow_yaml_1_2(value, read):
    data = load_source_text(f"a: {value}\n").data["a"]
    assert data == read and type(data) is type(read)


def test_non_finite_floats_are_read_for_the_schema_to_refuse():
    data = load_source_text("a: [.inf, -.Inf, .nan]\n").data["a"]
    assert data[0] == math.inf and data[1] == -math.inf and math.isnan(data[2])


@pytest.mark.parametrize(
    "value, message, hint",
    [
        ("1:30", "`1:30` is the number 90 in YAML 1.1 (base 60) but text in YAML 1.2", "write `90`"),
        ("010", "`010` is the number 8 in YAML 1.1 (octal) but the number 10 in YAML 1.2", "write `10` or `8`"),
        ("-010", "is the number -8 in YAML 1.1 (octal) but the number -10", "write `-10` or `-8`"),
        ("0b101", "`0b101` is the number 5 in YAML 1.1 (binary) but text", "write `5`"),
        ("1_000", "`1_000` is the number 1000 in YAML 1.1 (digits grouped with `_`) but text", "write `1000`"),
        ("1_000.5", "the number 1000.5 in YAML 1.1", "write `1000.5`"),
        ("-0x1F", "the number -31 in YAML 1.1 (hexadecimal) but text", "write `-31`"),
        ("yes", "`yes` is the boolean `true` in YAML 1.1 but text in YAML 1.2", "write `true`"),
        ("No", "`No` is the boolean `false` in YAML 1.1", "write `false`"),
        ("on", "`on` is the boolean `true`", "or quote `'on'` if it is text"),
        ("OFF", "`OFF` is the boolean `false`", "write `false`"),
        ("1e400", "`1e400` is beyond the range of a float", "within ±1.8e308"),
    ],
)
def test_yaml_1_1_surprises_are_refused_where_they_are(value, message, hint):
    with pytest.raises(ModelError) as raised:
        load_source_text(f"mechc: 1\nparameters:\n  m: {value}\n", file="m.yaml")
    (diagnostic,) = raised.value.diagnostics
    assert message in diagnostic.message and hint in diagnostic.hint
    assert (diagnostic.span.line, diagnostic.span.column, diagnostic.span.length) == (3, 6, len(value))


def test_a_yaml_1_1_boolean_as_a_key_is_a_name():
    assert load_source_text("on: 1\nno: 2\n").data == {"on": 1, "no": 2}


@pytest.mark.parametrize(
    "text, where, message, hint",
    [
        ("a:\n  b: 1\n c: 2\n", (3, 2), "indentation of this line (1 space) matches no level above it",
         "indent it by 0 spaces like `a:` (line 1) or by 2 spaces like `b:` (line 2)"),
        ("a:\n    b:\n        c: 1\n\n      # a comment\n      d: 2\n", (6, 7), "(6 spaces) matches no level",
         "by 4 spaces like `b:` (line 2) or by 8 spaces like `c:` (line 3)"),
        ("a:\n  - 1\n - 2\n", (3, 2), "(1 space) matches no level", "by 0 spaces like `a:` (line 1) or by 2"),
        ("a:\n  b: 1\n  - 2\n", (3, 3), "a list item `-` cannot stand among the keys of a mapping",
         "put the list under a key of its own"),
    ],
)  # fmt: skip
def test_bad_indentation_says_which_indentations_would_fit(text, where, message, hint):
    with pytest.raises(ModelError) as raised:
        load_source_text(text, file="m.yaml")
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.span.line, diagnostic.span.column) == where
    assert message in diagnostic.message and "<block end>" not in diagnostic.message
    assert hint in diagnostic.hint


def test_dates_stay_text_and_merge_keys_are_plain_keys():
    document = load_source_text("a: 2020-01-01\n<<: {b: 1}\n")
    assert document.data == {"a": "2020-01-01", "<<": {"b": 1}}


def test_load_source_reads_files(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_bytes(b"\xef\xbb\xbfmechc: 1\r\nname: x\r\n")
    document = load_source(path)
    assert document.data == {"mechc": 1, "name": "x"}
    assert document.span(("name",)).line == 2 and document.file == str(path)


def test_unreadable_files_are_model_errors(tmp_path):
    with pytest.raises(ModelError, match="cannot read"):
        load_source(tmp_path / "missing.yaml")
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"a: caf\xe9\n")
    with pytest.raises(ModelError, match="not valid UTF-8"):
        load_source(path)


@given(st.text(alphabet=st.sampled_from("ab:-[]{}'\"\n #&*!|>\t1."), max_size=40))
def test_any_text_loads_or_is_a_model_error(text):
    try:
        document = load_source_text(text)
    except ModelError as error:
        assert error.diagnostics
    else:
        assert isinstance(document.data, dict)
        for loc in document.locations:
            document.span(loc)
            document.key_span(loc)
            document.text_span(loc, 3, 2)

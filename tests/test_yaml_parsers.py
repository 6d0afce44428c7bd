"""libyaml's parser reads a model file exactly as the pure-Python reference does (``mechc.source.loader``).

Model files are composed with libyaml's scanner and parser (C) under PyYAML's composer, and
read again by the pure-Python ``ModelLoader`` whenever libyaml finds a problem. So the rule
that must hold is: whatever libyaml accepts, the reference accepts too, with the same node
graph (kinds, tags, values, scalar styles, start and end marks, untagged scalars), and
``load_source_text`` gives the same document (data and locations) or the same diagnostics.
Checked on every shipped model, every file of the bad-model catalogue, and generated text
built from the pieces where YAML parsers are known to disagree (tabs, flow collections, block
scalars, tags, anchors, special numbers, odd characters).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mechc.errors import ModelError
from mechc.source import loader

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted(ROOT.glob("models/*.yaml")) + sorted(ROOT.glob("tests/bad_models/*.yaml"))

pytestmark = pytest.mark.skipif(loader.LibyamlModelLoader is None, reason="PyYAML was built without libyaml")


def _graph(parser, text: str):
    """The composed graph of ``text`` as plain tuples, or the class of the error the parser raised."""
    reader = parser(text)
    try:
        root = reader.get_single_node()
    except Exception as error:  # noqa: BLE001 - the kind of failure is what is compared
        return ("error", type(error).__name__)
    finally:
        reader.dispose()
    untagged = reader.untagged_scalars

    def plain(node):
        marks = (node.start_mark.line, node.start_mark.column, node.end_mark.line, node.end_mark.column)
        if isinstance(node.value, list):  # a sequence's items, or a mapping's (key, value) pairs
            items = [tuple(map(plain, item)) if isinstance(item, tuple) else plain(item) for item in node.value]
            return (type(node).__name__, node.tag, marks, tuple(items))
        return (type(node).__name__, node.tag, marks, node.value, node.style, id(node) in untagged)

    return ("graph", plain(root) if root is not None else None)


def _document(text: str, monkeypatch, fast: bool):
    with monkeypatch.context() as patch:
        if not fast:
            patch.setattr(loader, "LibyamlModelLoader", None)
        try:
            document = loader.load_source_text(text, file="m.yaml")
        except ModelError as error:
            return ("diagnostics", str(error))
    return ("document", document.data, dict(document.locations))


def _agree(text: str, monkeypatch) -> None:
    fast = _graph(loader.LibyamlModelLoader, text) if loader.libyaml_reads(text) else ("not tried",)
    if fast[0] == "graph":  # libyaml's reading is used only when it accepts the text
        assert fast == _graph(loader.ModelLoader, text)
    assert _document(text, monkeypatch, fast=True) == _document(text, monkeypatch, fast=False)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_shipped_and_catalogued_file_reads_the_same(path, monkeypatch):
    _agree(path.read_text(encoding="utf-8"), monkeypatch)


_SCALARS = st.sampled_from([
    "1", "-2.5", "1e5", "1.0e5", "2.3763e6", "0x1F", "0o17", "010", "1_000", ".inf", "-.Inf", ".nan", "~",
    "null", "true", "yes", "No", "on", "12:30", "0b101", "a b", "'q'", "'it''s'", '"d\\"q"', '"\\x41"',
    '"\\u00e9"', "é", "π/2", "x: y", "a#b", "a #c", "- x", "[1, 2]", "{a: 1}", "[a, {b: [c]}]", "{", "]",
    "!!str 1", "!!float 1", "!!python/object:os.system x", "!custom x", "&a 1", "*a", "|\n  text\n  more",
    ">-\n  folded\n  text", "|+\n  keep\n", "\t1", "a\tb", "\x85", "\u2028", "\x00", "\ufeff", "@x", "`x",
    "%x", "? complex", "---", "...", "''", '""', "", " ", "-", ":", "1e400", "theta_dot*2 + sin(x)",
])  # fmt: skip
_KEYS = st.sampled_from(["mechc", "name", "a", "b", "g", "q", "x y", "'k'", '"k"', "1", "null", "? k", "-", "a:"])
_LINE = st.tuples(st.integers(0, 6), _KEYS, _SCALARS, st.sampled_from(["", " # note", "  #", "\t"]))


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lines=st.lists(_LINE, max_size=8), kind=st.sampled_from(["mapping", "sequence", "bare"]))
def test_generated_text_reads_the_same(lines, kind, monkeypatch):
    """Generated documents: libyaml never accepts what the reference refuses, nor reads it differently."""
    rows = []
    for indent, key, scalar, comment in lines:
        head = {"mapping": f"{key}: ", "sequence": "- ", "bare": ""}[kind]
        rows.append(" " * indent + head + scalar + comment)
    _agree("\n".join(rows) + "\n", monkeypatch)


def test_an_alias_is_refused_by_both():
    """The first parser's refusal of an alias sends the file to the reference, which refuses it with a location."""
    with pytest.raises(ModelError, match=r"m\.yaml:2:4: .*aliases are not allowed"):
        loader.load_source_text("a: &x 1\nb: *x\n", file="m.yaml")

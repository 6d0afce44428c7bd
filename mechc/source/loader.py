"""Read YAML into plain Python while remembering where every value came from.

The text is composed into a node graph by PyYAML's composer over libyaml's parser
(``LibyamlModelLoader``; the pure-Python ``ModelLoader``, a ``yaml.SafeLoader``, is the
reference: it reads every text libyaml finds a problem in, so messages are its own) and
converted to dicts, lists and scalars here, so that each value's position,
its key's position and its scalar style are recorded under its loc path (the
tuple of keys and indices that pydantic also uses).  Nothing user-controlled
ever reaches a constructor that can build arbitrary objects.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml
from yaml.composer import Composer
from yaml.constructor import SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode
from yaml.resolver import Resolver

from ..errors import Diagnostic, ModelError, SourceSpan
from .document import NodeLocation, SourceDocument, split_lines
from .model_file import read_model_file
from .yaml_core_schema import TAG, construct_float, construct_int, install_core_schema, yaml11_disagreement
from .yaml_errors import diagnostic_from_yaml_error

_TAG = TAG
_SCALAR_CONSTRUCTORS = {
    _TAG + "str": "construct_yaml_str",
    _TAG + "int": "construct_yaml_int",
    _TAG + "float": "construct_yaml_float",
    _TAG + "bool": "construct_yaml_bool",
    _TAG + "null": "construct_yaml_null",
}
MAX_DEPTH = 50
"""Nesting of mappings and lists; a model needs four levels."""
MAX_CHARACTERS = 2_000_000
"""Length of a model file: bounds parse time and memory (a large model is tens of kilobytes)."""


class _AliasRefused(Exception):
    def __init__(self, event: yaml.AliasEvent):
        super().__init__(event.anchor)
        self.event = event


class _ModelComposition:
    """What both parsers compose with: aliases refused, untagged scalars recorded, YAML 1.2 numbers.

    Aliases are refused outright: expanding them is the "billion laughs" attack
    and a model never needs to share a subtree.
    """

    untagged_scalars: set[int]
    """``id`` of each scalar node whose tag was resolved from its text (no `!!tag` written)."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            raise _AliasRefused(self.peek_event())
        return super().compose_node(parent, index)

    def compose_scalar_node(self, anchor):
        untagged = self.peek_event().tag is None
        node = super().compose_scalar_node(anchor)
        if untagged:
            self.untagged_scalars.add(id(node))
        if node.style == "":  # libyaml's plain style; PyYAML's is None
            node.style = None
        return node

    def construct_yaml_int(self, node):
        return construct_int(node)

    def construct_yaml_float(self, node):
        return construct_float(node)


class ModelLoader(_ModelComposition, yaml.SafeLoader):
    """Safe loader with the YAML 1.2 core schema (``yaml_core_schema.py``) and no aliases, in pure Python:
    the reference reading of a model file, and the one whose messages a file that does not parse gets."""

    def __init__(self, stream):
        super().__init__(stream)
        self.untagged_scalars = set()


install_core_schema(ModelLoader)

try:
    from yaml._yaml import CParser
except ImportError:  # PyYAML built without libyaml: the pure-Python loader reads every file
    CParser = None

if CParser is not None:

    class LibyamlModelLoader(_ModelComposition, Composer, CParser, SafeConstructor, Resolver):
        """``ModelLoader`` with libyaml's scanner and parser (C) under PyYAML's composer: the same node graph,
        marks, tags and styles (``tests/test_yaml_parsers.py`` holds them equal), about 10 times faster."""

        def __init__(self, stream):
            CParser.__init__(self, stream)
            Composer.__init__(self)
            SafeConstructor.__init__(self)
            Resolver.__init__(self)
            self.untagged_scalars = set()

    install_core_schema(LibyamlModelLoader)
else:
    LibyamlModelLoader = None


_READ_APART = re.compile("[\ufeff\t]")
"""Characters the parsers read differently: PyYAML gives a byte-order mark no column, and refuses tabs in
places libyaml takes them (after a value, ``mechc: 1<tab>``). Text with one is read by the reference alone."""


def libyaml_reads(text: str) -> bool:
    """Whether ``compose`` tries libyaml on ``text`` first (it is there, and no character is read apart)."""
    return LibyamlModelLoader is not None and not _READ_APART.search(text)


def compose(text: str):
    """(loader, root node) of ``text``: libyaml first; on any problem the pure-Python parser reads the text
    again, so that a file that does not parse gets the reference's message (and the reference's reading)."""
    if libyaml_reads(text):
        loader = LibyamlModelLoader(text)
        try:
            return loader, loader.get_single_node()
        except (yaml.YAMLError, _AliasRefused, RecursionError):
            pass
        finally:
            loader.dispose()
    loader = ModelLoader(text)
    try:
        return loader, loader.get_single_node()
    finally:
        loader.dispose()


def load_source(path: str | Path) -> SourceDocument:
    """Read a model file; ``ModelError`` for unreadable, non-UTF-8 or invalid YAML.

    Every command reads models through here; ``read_model_file`` refuses links out of
    the model root, files that are not regular and files beyond the size limit.
    """
    file = str(path)
    raw = read_model_file(path)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise ModelError(
            Diagnostic(
                f"the file is not valid UTF-8 (byte {error.start})",
                SourceSpan(file, line, 1),
                "save the model file as UTF-8",
            )
        ) from None
    return load_source_text(text, file=file)


def load_source_text(text: str, file: str = "<string>") -> SourceDocument:
    """Parse model text; every value's position is kept for later error messages."""
    if len(text) > MAX_CHARACTERS:
        raise ModelError(
            Diagnostic(
                f"the model file is {len(text)} characters long; the limit is {MAX_CHARACTERS}",
                SourceSpan(file, 1, 1),
                "split repeated structure into definitions",
            )
        )
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = split_lines(text)
    try:
        loader, root = compose(text)
    except _AliasRefused as refused:
        mark = refused.event.start_mark
        raise ModelError(
            Diagnostic(
                f"YAML aliases are not allowed (`*{refused.event.anchor}`)",
                _span(file, lines, mark.line, mark.column, len(refused.event.anchor) + 1),
                "write the value out in full",
            )
        ) from None
    except yaml.YAMLError as error:
        raise ModelError(diagnostic_from_yaml_error(error, file, lines)) from None
    except RecursionError:
        raise ModelError(Diagnostic("the YAML is nested too deeply", SourceSpan(file, 1, 1))) from None
    if root is None:
        raise ModelError(
            Diagnostic("the model file is empty", SourceSpan(file, 1, 1), "start with `mechc: 1`")
        )
    converter = _Converter(loader, file, lines)
    if not isinstance(root, MappingNode):
        converter.problem(root, "the top level of a model must be a mapping of fields", "start with `mechc: 1`")
        raise ModelError(converter.problems)
    data = converter.convert(root, (), None)
    if converter.problems:
        raise ModelError(converter.problems)
    return SourceDocument(file=file, text=text, data=data, locations=converter.locations)


class _Converter:
    """Node graph -> plain Python, recording a ``NodeLocation`` per loc path."""

    def __init__(self, loader: ModelLoader, file: str, lines: tuple[str, ...]):
        self.loader = loader
        self.file = file
        self.lines = lines
        self.locations: dict[tuple, NodeLocation] = {}
        self.problems: list[Diagnostic] = []

    def problem(self, node: Node, message: str, hint: str | None = None) -> None:
        start, end = node.start_mark, node.end_mark
        length = end.column - start.column if end.line == start.line else 1
        span = _span(self.file, self.lines, start.line, start.column, length)
        self.problems.append(Diagnostic(message, span, hint))

    def convert(self, node: Node, loc: tuple, key: ScalarNode | None):
        self.locations[loc] = NodeLocation.of(node, key)
        if len(loc) > MAX_DEPTH:
            self.problem(node, f"the YAML is nested more than {MAX_DEPTH} levels deep")
            return None
        if isinstance(node, MappingNode):
            return self._mapping(node, loc)
        if isinstance(node, SequenceNode):
            if node.tag != _TAG + "seq":
                self._refuse_tag(node)
            return [self.convert(item, loc + (index,), None) for index, item in enumerate(node.value)]
        return self._scalar(node)

    def _mapping(self, node: MappingNode, loc: tuple) -> dict:
        if node.tag != _TAG + "map":
            self._refuse_tag(node)
        result: dict = {}
        first_line: dict[str, int] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                kind = "a mapping" if isinstance(key_node, MappingNode) else "a list"
                self.problem(key_node, f"a key must be a name, not {kind}")
                continue
            if key_node.tag not in _SCALAR_CONSTRUCTORS:
                self._refuse_tag(key_node)
            name = key_node.value
            if name in first_line:
                self.problem(
                    key_node,
                    f"duplicate key `{name}` (first defined on line {first_line[name] + 1})",
                    "remove one of them or rename it",
                )
                continue
            first_line[name] = key_node.start_mark.line
            result[name] = self.convert(value_node, loc + (name,), key_node)
        return result

    def _scalar(self, node: ScalarNode):
        method = _SCALAR_CONSTRUCTORS.get(node.tag)
        if method is None:
            self._refuse_tag(node)
            return node.value
        try:
            value = getattr(self.loader, method)(node)
        except (ValueError, yaml.YAMLError) as error:
            if node.style is None and node.tag == _TAG + "float":  # a plain float beyond the float range
                self.problem(node, str(error), "write a number within ±1.8e308")
            else:
                tag = node.tag.removeprefix(_TAG)
                self.problem(node, f"`{node.value}` is not a valid !!{tag}", "remove the tag")
            return node.value
        plain = node.style is None and id(node) in self.loader.untagged_scalars
        disagreement = yaml11_disagreement(self.loader, node, value) if plain else None
        if disagreement is not None:
            self.problem(node, *disagreement)
        return value

    def _refuse_tag(self, node: Node) -> None:
        tag = node.tag.replace(_TAG, "!!")
        self.problem(node, f"the YAML tag `{tag}` is not allowed", "remove the tag; a model holds only plain values")


def _span(file: str, lines: tuple[str, ...], line: int, column: int, length: int = 1) -> SourceSpan:
    text = lines[line] if 0 <= line < len(lines) else ""
    return SourceSpan(file, line + 1, column + 1, max(1, length), text)

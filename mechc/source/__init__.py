"""Stage 1: YAML model text -> plain data with the file position of every value."""

from __future__ import annotations

from .document import NodeLocation as NodeLocation
from .document import SourceDocument as SourceDocument
from .loader import ModelLoader as ModelLoader
from .loader import load_source as load_source
from .loader import load_source_text as load_source_text

__all__ = ["NodeLocation", "SourceDocument", "ModelLoader", "load_source", "load_source_text"]

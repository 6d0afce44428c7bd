"""A ``CompiledModel`` across processes: pickled as its model text, rebuilt from the cache by content hash.

A compiled model holds a generated module and numba objects, which do not pickle. What
defines it is its model text: ``pickle`` keeps the text, the file name (for messages)
and the content hash; unpickling validates the text and loads the module from the
receiving side's cache (compiling it there if it is missing, as ``compile_model`` does),
then checks that the content hash is the same: a worker with another mechc version or
symengine would otherwise run other code under the same name.
"""

from __future__ import annotations

from typing import Any


def reduce_compiled(compiled: Any) -> tuple:
    """``__reduce__`` of a ``CompiledModel``."""
    file = compiled.model.source.file if compiled.model is not None else "<pickled model>"
    return rebuild_compiled, (compiled.source_text, file, compiled.content_hash)


def rebuild_compiled(source_text: str, file: str, content_hash: str):
    """The compiled model of ``source_text``, from this process's cache (see the module docstring)."""
    from ..errors import MechcError
    from ..pipeline import compile_model
    from ..schema import validate
    from ..source import load_source_text

    compiled = compile_model(validate(load_source_text(source_text, file=file)))
    if compiled.content_hash != content_hash:
        raise MechcError(
            f"the model `{file}` rebuilt here has content hash {compiled.content_hash[:12]}, not "
            f"{content_hash[:12]} as where it was pickled: the two sides run different mechc, symengine or "
            "Python versions. Install the same versions on every worker."
        )
    return compiled

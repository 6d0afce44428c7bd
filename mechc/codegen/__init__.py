"""Stage 5: code generation (symengine -> Python source with CSE -> numba, cached on disk)."""

from .compiled_model import CompiledModel as CompiledModel
from .generate import generate as generate
from .generate import load_cached as load_cached
from .generate import module_source as module_source

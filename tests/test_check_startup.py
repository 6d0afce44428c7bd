"""`mechc check -j N` on a warm cache: what the parent imports before forking its workers, and what
they import. The schema is loaded on first use, so the command line itself is light; the workers
share the parent's imports of the pipeline and never import numba unless a model compiles."""

from __future__ import annotations

import subprocess
import sys

from .conftest import ROOT


def _run(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT).stdout


def test_importing_the_command_line_builds_no_pydantic_model():
    """`import mechc.cli` (every command, their help texts) leaves the schema's pydantic models unbuilt."""
    out = _run("import sys\nimport mechc.cli\n"
               "print('LOADED', [m for m in ('pydantic', 'mechc.schema.model', 'numpy') if m in sys.modules])\n")  # fmt: skip
    assert "LOADED []" in out


def test_the_schema_names_load_on_first_use_and_are_the_submodules_objects():
    code = (
        "import sys\n"
        "import mechc.schema.integrators\n"
        "print('MODEL', 'mechc.schema.model' in sys.modules)\n"
        "import mechc.schema as schema\n"
        "from mechc.schema import validate\n"
        "from mechc.schema.validate import validate as function\n"
        "print('VALIDATE', validate is function, callable(validate))\n"
        "import importlib\n"
        "same = all(getattr(schema, n) is getattr(importlib.import_module('mechc.schema.' + schema._WHERE[n]), n)\n"
        "           for n in schema.__all__)\n"
        "print('ALL', same, sorted(schema.__all__) == sorted(n for n in dir(schema) if n in schema._WHERE))\n"
        "try:\n    schema.Nothing\nexcept AttributeError as e:\n    print('MISSING', e)\n"
    )
    out = _run(code)
    assert "MODEL False" in out and "VALIDATE True True" in out and "ALL True True" in out
    assert "MISSING module 'mechc.schema' has no attribute 'Nothing'" in out


def test_the_workers_share_the_parents_imports_and_import_no_numba():
    """The parent imports the warm pipeline before the fork (once, for every worker); a worker has it,
    and pyarrow (imported after the fork: it starts a thread), and not numba."""
    code = (
        "import sys\n"
        "def probe():\n"
        "    return [m in sys.modules for m in ('numba', 'mechc.schema.model', 'mechc.pipeline', 'pyarrow')]\n"
        "from mechc.cli.check import _start_workers\n"
        "pool = _start_workers(2)\n"
        "print('WORKER', pool.submit(probe).result())\n"
        "print('PARENT', 'numba' in sys.modules, 'pyarrow' in sys.modules)\n"
        "pool.shutdown()\n"
    )
    out = _run(code)
    assert "WORKER [False, True, True, True]" in out and "PARENT False False" in out

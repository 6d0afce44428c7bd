"""The ``mechc`` command line: thin commands over the Python API.

Importing this package imports typer and rich only; each command imports the
stages it needs when it runs, so ``mechc --help`` and ``mechc validate`` never
load numba, sympy, symengine or rerun.
"""

from __future__ import annotations

import typer

from .. import __version__
from . import check as _check
from . import equations as _equations
from . import inspect as _inspect
from . import linearize as _linearize
from . import schema as _schema
from . import simulate as _simulate
from . import sweep as _sweep
from . import validate as _validate

app = typer.Typer(
    name="mechc",
    help="mechc: a declarative model compiler for mechanical systems (YAML model -> equations -> numba -> rerun).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"mechc {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version and exit."),
) -> None:
    """mechc: a declarative model compiler for mechanical systems."""


app.command("validate")(_validate.validate)
app.command("simulate")(_simulate.simulate)
app.command("check")(_check.check)
app.command("equations")(_equations.equations)
app.command("schema")(_schema.schema)
app.command("inspect")(_inspect.inspect)
app.command("sweep")(_sweep.sweep)
app.command("linearize")(_linearize.linearize)
app.command("trim")(_linearize.trim)


def main() -> None:
    """Console-script entry point.

    After the command has finished (every output file is closed and renamed, the
    rerun stream disconnected), exit handlers run and the process ends without
    tearing down the interpreter: unloading numba's LLVM objects and rerun's native
    threads adds 0.3-0.5 s to every run (measured) and does nothing for the user.
    SIGTERM is handled like Ctrl-C (``_signals``), so it leaves no temporary files.
    """
    import atexit
    import os
    import sys

    from ._signals import install_termination_handler

    install_termination_handler()
    code = 0
    try:
        app()
    except SystemExit as done:
        code = done.code if isinstance(done.code, int) else (0 if done.code is None else 1)
    atexit._run_exitfuncs()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)

"""The expression language is the security boundary: hostile text is refused, never run.

Model files arrive in pull requests that CI runs.  These tests feed the parser
injection attempts and resource attacks, check that live payloads leave no
trace, watch ``eval``/``exec``/``compile``/``sympify`` at run time, and grep
mechc's source for them.
"""

from __future__ import annotations

import ast
import builtins
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

import mechc
from mechc.expr import ExpressionError, evaluate, parse_expression, to_symengine
from mechc.expr.limits import MAX_DEPTH, MAX_NODES, MAX_TEXT_LENGTH

NAMES = frozenset({"x", "y"})
SECONDS = 5.0  # refusals take at most about a second (50 000 nodes); this catches hangs


def _chars(text: str) -> str:
    """``text`` spelled without quotes, as ``chr(116)+chr(111)+...``."""
    return "+".join(f"chr({ord(c)})" for c in text)


# Each of these creates the file MARKER in the working directory when Python runs it.
MARKER_PAYLOADS = [
    "__import__('os').system('touch MARKER')",
    f"__import__({_chars('os')}).system({_chars('touch MARKER')})",
    "open('MARKER', 'w')",
    f"open({_chars('MARKER')}, {_chars('w')})",
    "exec(\"open('MARKER', 'w')\")",
    "eval(\"open('MARKER', 'w')\")",
    "f\"{open('MARKER', 'w')}\"",
    "[open('MARKER', 'w') for _ in (1,)]",
    "(lambda: open('MARKER', 'w'))()",
    f"getattr(__builtins__, {_chars('open')})({_chars('MARKER')}, {_chars('w')})",
    f"(m := __import__({_chars('os')})).system({_chars('touch MARKER')})",
]

INJECTIONS = MARKER_PAYLOADS + [
    "().__class__.__bases__[0].__subclasses__()",
    "().__class__.__base__.__subclasses__()[0]",
    "x.__class__.__mro__",
    "sin.__globals__",
    "sin.__class__",
    "sin(x).__class__",
    "x.real",
    "x.conjugate()",
    "__builtins__",
    "__import__",
    "eval(chr(49))",
    "exec(x)",
    "compile(x, x, x)",
    "globals()",
    "locals()",
    "vars()",
    "breakpoint()",
    "input()",
    "print(x)",
    "type(x)",
    "lambda: 0",
    "[x for x in ()]",
    "{x for x in ()}",
    "(x for x in ())",
    "f'{x}'",
    "rf'x'",
    "x if x else x",
    "(x := 1)",
    "sin(*x)",
    "sin(**x)",
    "max(x, y, key=x)",
    "(yield x)",
    "await x",
    "x; import os",
    "x\nimport os",
    "# comment\n__import__",
    "where(__import__(x) > 0, 1, 2)",
    "ｏｐｅｎ(x)",  # fullwidth: Python reads it as open
    "𝐞𝐯𝐚𝐥(x)",  # mathematical bold: Python reads it as eval
    "x\x00__import__",
    "x + '\ud800'",
    "9**9**9",
    "2**10**10",
    "(9**64)**64**64",
    "1e400",
    "-1e400",
    "(" * 10_000 + "x" + ")" * 10_000,
    "[" * 10_000,
    "sin(" * 10_000 + "x" + ")" * 10_000,
    "-" * 100_000 + "x",
    "not " * 40_000 + "x",
    "x" + ".x" * 50_000,
    "x" + "()" * 50_000,
    "x**" * 50_000 + "x",
    "x+" * (MAX_TEXT_LENGTH // 2 + 1) + "x",
    "max(" + ", ".join(["x"] * (MAX_NODES + 1)) + ")",
]


@pytest.mark.parametrize("text", INJECTIONS, ids=[repr(t[:40]) for t in INJECTIONS])
@pytest.mark.parametrize("allow_comparisons", [False, True])
def test_injection_is_refused(text, allow_comparisons):
    started = time.perf_counter()
    with pytest.raises(ExpressionError):
        parse_expression(text, names=NAMES, allow_comparisons=allow_comparisons)
    assert time.perf_counter() - started < SECONDS


def test_marker_payloads_are_live_when_python_runs_them(tmp_path):
    # The control: each payload really creates MARKER when run as Python code.
    for payload in MARKER_PAYLOADS:
        marker = tmp_path / "MARKER"
        marker.unlink(missing_ok=True)
        subprocess.run([sys.executable, "-c", payload], cwd=tmp_path, check=False, capture_output=True)
        assert marker.exists(), payload


def test_refused_payloads_leave_no_trace(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for payload in MARKER_PAYLOADS:
        try:
            expression = parse_expression(payload, names=NAMES)
        except ExpressionError:
            continue
        evaluate(expression, {"x": 1.0, "y": 2.0})  # would be a failure anyway; run it to be sure
        pytest.fail(f"accepted {payload!r}")
    assert not (tmp_path / "MARKER").exists()
    assert list(tmp_path.iterdir()) == []


VALID = [
    "0.5*x*y**2 - 9.81*x*cos(y) + where(x > 0 and not y < 1, abs(x), min(x, y, 2))",
    "atan2(y, x) + sign(x) * max(x, y) + sqrt(exp(x)) + log(1 + x**2) + t*pi*e",
    "tan(x) + asin(0.5) + acos(0.5) + atan(x) + sinh(x) + cosh(x) + tanh(x) + sin(x)",
]


def test_nothing_reaches_eval_exec_compile_or_sympify_at_run_time(monkeypatch):
    import symengine
    import sympy
    import sympy.parsing.sympy_parser

    import mechc.expr.symbolic  # noqa: F401  (imported now: importing compiles and execs the module)

    real_compile = builtins.compile
    compiled_flags = []

    def forbidden(*args, **kwargs):
        raise AssertionError(f"called with {args!r}")

    def only_ast(source, filename, mode, flags=0, *args, **kwargs):
        compiled_flags.append(flags)
        if not flags & ast.PyCF_ONLY_AST:
            raise AssertionError("compile() called to make code, not an ast")
        return real_compile(source, filename, mode, flags, *args, **kwargs)

    for module, name in [(builtins, "eval"), (builtins, "exec"), (symengine, "sympify"), (sympy, "sympify")]:
        monkeypatch.setattr(module, name, forbidden)
    monkeypatch.setattr(sympy.parsing.sympy_parser, "parse_expr", forbidden)
    monkeypatch.setattr(builtins, "compile", only_ast)
    symbols = {name: symengine.Symbol(name) for name in ("x", "y", "t")}
    for text in VALID:
        expression = parse_expression(text, names=NAMES)
        to_symengine(expression, symbols).diff(symbols["x"])
        evaluate(expression, {"x": 0.3, "y": 0.7, "t": 1.0})
    for text in INJECTIONS[:40]:
        with pytest.raises(ExpressionError):
            parse_expression(text, names=NAMES)
    monkeypatch.undo()
    assert compiled_flags, "ast.parse goes through compile(); the watch saw nothing"


_FORBIDDEN_CALLS = re.compile(r"\b(eval|exec|sympify|parse_expr)\(")
_BUILTIN_COMPILE = re.compile(r"(?<![\w.])compile\(")
_PACKAGE = Path(mechc.__file__).parent


def test_source_never_calls_eval_exec_or_sympify():
    offenders = []
    for path in sorted(_PACKAGE.rglob("*.py")):
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            if _FORBIDDEN_CALLS.search(line):
                offenders.append(f"{path.relative_to(_PACKAGE.parent)}:{number}: {line.strip()}")
    assert offenders == []


def test_expression_package_never_calls_compile_or_imports_dynamically():
    for path in sorted((_PACKAGE / "expr").glob("*.py")):
        source = path.read_text(encoding="utf-8")
        assert not _BUILTIN_COMPILE.search(source), path.name
        assert "__import__" not in source and "importlib" not in source, path.name


def test_parsing_imports_no_heavy_library():
    script = (
        "import sys\n"
        "from mechc.expr import parse_expression\n"
        "parse_expression('where(x > 0, sin(x), 0.5*x**2)', names={'x'})\n"
        "heavy = sorted({m.split('.')[0] for m in sys.modules} & {'sympy', 'symengine', 'numba'})\n"
        "print(','.join(heavy))\n"
    )
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == ""


def test_only_the_symbolic_module_imports_symengine():
    for path in sorted((_PACKAGE / "expr").glob("*.py")):
        imported = set()
        for statement in ast.parse(path.read_text(encoding="utf-8")).body:  # module level only
            if isinstance(statement, ast.Import):
                imported |= {alias.name.split(".")[0] for alias in statement.names}
            elif isinstance(statement, ast.ImportFrom) and statement.level == 0:
                imported.add((statement.module or "").split(".")[0])
        allowed = {"symengine"} if path.name == "symbolic.py" else set()
        assert imported & {"sympy", "symengine", "numba"} <= allowed, path.name


def test_limits_are_refused_with_their_reason():
    with pytest.raises(ExpressionError, match=f"limit is {MAX_TEXT_LENGTH}"):
        parse_expression("x" * (MAX_TEXT_LENGTH + 1), names=NAMES)
    with pytest.raises(ExpressionError, match=f"more than {MAX_DEPTH} deep"):
        parse_expression("(" * 10_000 + "x" + ")" * 10_000, names=NAMES)
    with pytest.raises(ExpressionError, match=f"more than {MAX_NODES} parts"):
        parse_expression("max(" + ",".join(["x"] * (MAX_NODES + 1)) + ")", names=NAMES)
    with pytest.raises(ExpressionError, match="too deeply nested or too long to parse"):
        parse_expression("-" * 100_000 + "x", names=NAMES)

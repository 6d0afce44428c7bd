"""A straight-line kernel's Python source as LLVM IR, with numba's semantics and no numba typing.

A generated kernel (``rhs``, ``observe`` ...) is mostly thousands of float operations
in the calling convention of :mod:`mechc.codegen.kernel_abi`. numba spends about 1 ms of
CPU per operation typing and lowering it; :func:`translate` writes the same operations,
in the order of the source, as LLVM IR directly, which numba's own code generator then
optimises and compiles (:mod:`mechc.codegen.object_cache`).

The subset (anything else raises :class:`Unsupported`, and the kernel stays a numba
cfunc; the decision depends on the source only):

* statements: ``name = e``, ``name op= e``, ``ptr[k] = e`` (k a non-negative int
  literal, ptr an argument after ``t``), ``if e: ... else: ...``, ``return <int literal>``,
  docstrings and ``pass``; every path ends in ``return``;
* expressions of type float64, int64 (literals only) or bool: literals, locals, ``t``,
  ``ptr[k]``; ``+ - * /`` and ``**`` of floats; unary ``-``, ``+``, ``not``; one comparison;
  ``a if c else b``; ``math.<f>``, ``abs``, ``max``, ``min`` and the module's ``_sign``.

Each expression is lowered as numba lowers it, so the machine code computes bit for bit
what the numba cfunc computes (the rules, construct by construct: :mod:`mechc.codegen.llvm_expressions`);
locals live in ``alloca`` slots of the entry block, as in numba's lowering, and LLVM's
passes turn them into registers.
"""

from __future__ import annotations

import ast

from .llvm_expressions import ARITHMETIC, BOOL, INT, ExpressionTranslator
from .llvm_expressions import Unsupported as Unsupported


def translate(function: ast.FunctionDef, symbol: str, *, helpers: dict[str, ast.FunctionDef] | None = None) -> str:
    """LLVM IR text of ``function`` as ``i64 @symbol(double t, double* ...)``; ``Unsupported`` outside the subset."""
    from llvmlite import ir

    return str(Translator(function, helpers or {}, ir).module(symbol))


def check(function: ast.FunctionDef, *, helpers: dict[str, ast.FunctionDef] | None = None) -> None:
    """Raise ``Unsupported`` exactly when :func:`translate` would, without building IR (no llvmlite)."""
    Translator(function, helpers or {}, None).check()


class Translator(ExpressionTranslator):
    """One pass over the statements; with ``ir`` None it only infers types and checks the subset."""

    # ---- entry points

    def check(self) -> None:
        if not self._block(self.function.body):
            raise Unsupported("a path of the kernel does not end in `return`")

    def module(self, symbol: str):
        ir = self.ir
        module = ir.Module(name=symbol)
        self.double, self.i64, self.i1 = ir.DoubleType(), ir.IntType(64), ir.IntType(1)
        pointer = self.double.as_pointer()
        kind = ir.FunctionType(self.i64, [self.double] + [pointer] * len(self.pointers))
        self.llvm_function = ir.Function(module, kind, name=symbol)
        self.arguments = list(self.llvm_function.args)
        self.entry = self.llvm_function.append_basic_block("entry")
        body = self.llvm_function.append_basic_block("body")
        self.builder = ir.IRBuilder(body)
        self.check()
        ir.IRBuilder(self.entry).branch(body)
        return module

    # ---- statements

    def _block(self, statements: list) -> bool:
        """Lower ``statements``; whether the block ended in a return."""
        for index, statement in enumerate(statements):
            if self._statement(statement):
                if index != len(statements) - 1:
                    raise Unsupported("statements after `return`")
                return True
        return False

    def _statement(self, node) -> bool:
        if isinstance(node, ast.Return):
            if not (isinstance(node.value, ast.Constant) and type(node.value.value) is int):
                raise Unsupported("`return` of anything but an int literal")
            if self.builder is not None:
                self.builder.ret(self.ir.Constant(self.i64, node.value.value))
            return True
        if isinstance(node, ast.Assign):
            if len(node.targets) != 1:
                raise Unsupported("chained assignment")
            self._assign(node.targets[0], node.value)
            return False
        if isinstance(node, ast.AugAssign):
            if not isinstance(node.target, ast.Name) or not isinstance(node.op, ARITHMETIC):
                raise Unsupported(f"augmented assignment `{ast.unparse(node)}`")
            binary = ast.BinOp(left=ast.Name(id=node.target.id, ctx=ast.Load()), op=node.op, right=node.value)
            self._assign(node.target, binary)
            return False
        if isinstance(node, ast.If):
            return self._if(node)
        if isinstance(node, ast.Pass) or (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
                                          and isinstance(node.value.value, str)):  # fmt: skip
            return False
        raise Unsupported(f"the statement `{ast.unparse(node).splitlines()[0]}`")

    def _assign(self, target, value) -> None:
        if isinstance(target, ast.Name):
            if target.id == self.time or target.id in self.pointers:
                raise Unsupported(f"assignment to the argument `{target.id}`")
            kind, result = self._expression(value)
            if kind == INT:
                raise Unsupported(f"an int local `{target.id}`")
            known = self.types.setdefault(target.id, kind)
            if known != kind:
                raise Unsupported(f"`{target.id}` holds both {known} and {kind}")
            if self.builder is not None:
                slot = self.slots.get(target.id)
                if slot is None:
                    slot = self.slots[target.id] = self._alloca(kind, target.id)
                self.builder.store(result, slot)
            return
        pointer = self._element(target)
        kind, result = self._expression(value)
        if kind == BOOL:
            raise Unsupported("a bool stored into a float64 buffer")
        if self.builder is not None:
            self.builder.store(self._float(kind, result), pointer)

    def _if(self, node: ast.If) -> bool:
        kind, condition = self._expression(node.test)
        if self.builder is None:
            returned = self._block(node.body)
            return self._block(node.orelse) and returned if node.orelse else False
        condition = self._truth(kind, condition)
        if not node.orelse:
            with self.builder.if_then(condition):
                self._block(node.body)
            return False
        with self.builder.if_else(condition) as (then, otherwise):
            with then:
                returned = self._block(node.body)
            with otherwise:
                returned = self._block(node.orelse) and returned
        if returned:  # both branches returned: the merge block is unreachable
            self.builder.unreachable()
        return returned

    def _alloca(self, kind: str, name: str):
        b = self.ir.IRBuilder(self.entry)
        return b.alloca(self.i1 if kind == BOOL else self.double, name=name)

"""The Jacobian kernel's source as LLVM IR whose column loops run W columns at once (SIMD lanes).

``jacobian_source`` writes the kernel as a scalar primal (the program and its local partials,
straight-line) followed, per column group, by ``for j in range(lo, hi):`` whose body is the
tangent program seeded by ``(j == i) * 1.0``. :func:`translate` lowers the primal exactly as
:mod:`mechc.codegen.llvm_kernel` lowers a straight-line kernel, and each column loop as a loop
over blocks of ``w = min(W, hi − lo)`` columns where every tangent local is a ``<w x double>``
vector (lane l is column ``start + l``), every primal local read in the loop a broadcast, and
``out[i, j] = e`` one store of ``w`` contiguous doubles at ``out + i·COLUMNS + start`` (``out``
is C-ordered rows × columns), emitted right after the assignment of ``e`` (nothing in the loop
reads ``out``: the vector is not kept live, and spilled, to the end of the block; about 5 % at
n = 50). The blocks start at ``lo, lo + w, …`` and the last one at ``hi − w``: it overlaps the
one before instead of being masked, and writes the same values.

Lane by lane the vector operations are the scalar ones (``fadd fsub fmul fdiv`` without
fast-math flags, so no contraction into FMA and no reassociation; ``−a`` as ``fsub −0.0, a``;
``(j == i) * 1.0`` as ``uitofp`` of the comparison times 1.0), so the kernel's result is bit
for bit the numba kernel's. ``W`` is 4 doubles where numba's code generator targets AVX (or
AVX-512: 8 lanes measured slower, :func:`lanes`), else 2.

The subset is the straight-line kernel's plus these loops: ``for j in range(lo, hi)`` with int
literal bounds, whose body assigns float expressions (``+ − * /``, unary ``−``, literals,
locals, ``(j == k) * …``) to names and to ``out[k, j]``. Anything else (the LU solve of a
non-tree model: ``np.empty``, ``_lu_solve``) raises ``Unsupported`` and the kernel stays numba's.
The calling convention: ``int64 jacobian(double t, double* x, double* p, double* wanted,
double* value, double* out)``, ``wanted`` one 0.0/1.0 per column group.
"""

from __future__ import annotations

import ast
import functools

from ..codegen.llvm_expressions import FLOAT, INT, Unsupported
from ..codegen.llvm_kernel import Translator

POINTERS = 5  # x, p, wanted, value, out
_VECTOR, _MASK = "vector", "mask"
_OPERATIONS = {ast.Add: "fadd", ast.Sub: "fsub", ast.Mult: "fmul", ast.Div: "fdiv"}


@functools.lru_cache(maxsize=1)
def lanes() -> int:
    """Lanes per column block: 4 (256 bits) where numba's code generator targets AVX (also AVX-512), else 2.

    Measured on the n-link chain (AVX-512 machine, µs per d q̈/d(q, v), W = 2 / 4 / 8 / 16):
    n = 50: 71 / 45 / 59 / 70; n = 20: 6.1 (W = 4) against 10.1 (W = 8). The tangent program
    has thousands of live vectors and most of them are spilled: 8 lanes double the bytes moved.
    """
    from numba.core.registry import cpu_target

    features = set(cpu_target.target_context.codegen().magic_tuple()[2].split(","))
    return 4 if "+avx" in features else 2


def translate(function: ast.FunctionDef, symbol: str, columns: int, width: int, *, helpers: dict | None = None) -> str:
    """LLVM IR text of the Jacobian kernel ``function`` (``out`` has ``columns`` columns), ``width`` lanes."""
    from llvmlite import ir

    return str(_VectorTranslator(function, helpers or {}, ir, columns, width).module(symbol))


def check(function: ast.FunctionDef, *, helpers: dict | None = None) -> None:
    """Raise ``Unsupported`` exactly when :func:`translate` would (no llvmlite)."""
    _VectorTranslator(function, helpers or {}, None, 1, 1).check()


class _VectorTranslator(Translator):
    """The straight-line translator, plus column loops lowered to vectors of lanes."""

    def __init__(self, function, helpers, ir, columns: int, width: int):
        super().__init__(function, helpers, ir)
        self.columns, self.width = columns, width
        if len(self.pointers) != POINTERS:
            raise Unsupported("the Jacobian kernel takes t, x, p, wanted, value and out")
        self.out = list(self.pointers)[-1]

    def _statement(self, node) -> bool:
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.Call) and ast.unparse(node.value.func).startswith("np."):
            raise Unsupported(f"the array `{ast.unparse(node)}` (the LU solve of a model whose dynamics is not a tree)")
        if isinstance(node, ast.For):
            self._loop(node)
            return False
        return super()._statement(node)

    def _loop(self, node: ast.For) -> None:
        iterator = node.iter
        bounds = iterator.args if isinstance(iterator, ast.Call) and ast.unparse(iterator.func) == "range" else []
        literal = all(isinstance(b, ast.Constant) and type(b.value) is int and 0 <= b.value < 2**31 for b in bounds)
        if not isinstance(node.target, ast.Name) or node.orelse or len(bounds) != 2 or iterator.keywords or not literal:
            raise Unsupported(f"the loop `{ast.unparse(node).splitlines()[0]}`")
        lo, hi = bounds[0].value, bounds[1].value
        self.index, self.vectors, self.broadcasts = node.target.id, {}, {}
        if self.index in self.types or self.index in self.pointers or self.index == self.time:
            raise Unsupported(f"the loop index `{self.index}` is also a local or an argument")
        if hi <= lo:
            return
        if self.builder is None:
            for statement in node.body:
                self._lane_statement(statement)
            return
        ir, b = self.ir, self.builder
        width = min(self.width, hi - lo)
        blocks = -(-(hi - lo) // width)
        self.vector = ir.VectorType(self.double, width)
        self.lane_count = width
        header, body, done = (self.llvm_function.append_basic_block(n) for n in ("columns", "block", "columns_done"))
        before = b.block
        b.branch(header)
        b.position_at_end(header)
        block = b.phi(self.i64)
        block.add_incoming(ir.Constant(self.i64, 0), before)
        b.cbranch(b.icmp_signed("<", block, ir.Constant(self.i64, blocks)), body, done)
        b.position_at_end(body)
        first = b.add(ir.Constant(self.i64, lo), b.mul(block, ir.Constant(self.i64, width)))
        last = ir.Constant(self.i64, hi - width)
        self.start = b.select(b.icmp_signed("<", first, last), first, last)
        offsets = ir.Constant(ir.VectorType(self.i64, width), list(range(width)))
        self.lane_index = b.add(self._splat(self.start, ir.VectorType(self.i64, width)), offsets)
        for statement in _stores_after_definitions(node.body):
            self._lane_statement(statement)
        block.add_incoming(b.add(block, ir.Constant(self.i64, 1)), b.block)
        b.branch(header)
        b.position_at_end(done)

    # ---- the loop body: every value is a vector of lanes (or an int literal)

    def _lane_statement(self, node) -> None:
        if not isinstance(node, ast.Assign) or len(node.targets) != 1:
            raise Unsupported(f"the statement `{ast.unparse(node).splitlines()[0]}` in a column loop")
        target = node.targets[0]
        kind, value = self._lane(node.value)
        if isinstance(target, ast.Name):
            if target.id in self.types or target.id in self.pointers or target.id in (self.time, self.index):
                raise Unsupported(f"`{target.id}` assigned in a column loop is also a local or an argument")
            self.vectors[target.id] = self._as_vector(kind, value)
            return
        index = target.slice if isinstance(target, ast.Subscript) else None
        if not (isinstance(target, ast.Subscript) and isinstance(target.value, ast.Name) and target.value.id == self.out
                and isinstance(index, ast.Tuple) and len(index.elts) == 2 and isinstance(index.elts[1], ast.Name)
                and index.elts[1].id == self.index and isinstance(index.elts[0], ast.Constant)
                and type(index.elts[0].value) is int and 0 <= index.elts[0].value < 2**31):  # fmt: skip
            raise Unsupported(f"the store `{ast.unparse(target)}` in a column loop (only out[row, j])")
        if self.builder is None:
            return
        b = self.builder
        offset = b.add(self.ir.Constant(self.i64, index.elts[0].value * self.columns), self.start)
        address = b.bitcast(b.gep(self.arguments[self.pointers[self.out]], [offset]), self.vector.as_pointer())
        b.store(self._as_vector(kind, value), address, align=8)

    def _lane(self, node):
        """(kind, value): a float vector, a bool vector (a comparison) or an int literal (a Python int)."""
        if isinstance(node, ast.Constant):
            kind, value = self._Constant(node)
            if kind == INT:
                return INT, value
            if kind != FLOAT:
                raise Unsupported(f"the literal `{ast.unparse(node)}` in a column loop")
            return _VECTOR, self._splat(value) if self.builder is not None else None
        if isinstance(node, ast.Name):
            if node.id in self.vectors:
                return _VECTOR, self.vectors[node.id]
            if node.id == self.index:
                raise Unsupported("the loop index outside `(j == k)`")
            kind, value = self._Name(node)  # a primal local (or t): the same value in every lane
            if kind != FLOAT:
                raise Unsupported(f"the {kind} `{node.id}` in a column loop")
            if self.builder is None:
                return _VECTOR, None
            if node.id not in self.broadcasts:
                self.broadcasts[node.id] = self._splat(value)
            return _VECTOR, self.broadcasts[node.id]
        if isinstance(node, ast.Compare):
            return self._seed(node)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            kind, value = self._lane(node.operand)
            if kind == INT:
                return INT, -value if isinstance(node.op, ast.USub) else value
            value = self._as_vector(kind, value)
            if self.builder is None or isinstance(node.op, ast.UAdd):
                return _VECTOR, value
            return _VECTOR, self.builder.fsub(self._splat(self.ir.Constant(self.double, -0.0)), value)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATIONS:
            left_kind, left = self._lane(node.left)
            right_kind, right = self._lane(node.right)
            if left_kind == INT and right_kind == INT:
                raise Unsupported(f"`{ast.unparse(node)}` is int arithmetic")
            left, right = self._as_vector(left_kind, left), self._as_vector(right_kind, right)
            if self.builder is None:
                return _VECTOR, None
            return _VECTOR, getattr(self.builder, _OPERATIONS[type(node.op)])(left, right)
        raise Unsupported(f"the expression `{ast.unparse(node)}` in a column loop")

    def _seed(self, node: ast.Compare):
        """``j == k``: lane l is column start + l (numba compares the int64 index with the literal)."""
        if not (len(node.ops) == 1 and isinstance(node.ops[0], ast.Eq) and isinstance(node.left, ast.Name)
                and node.left.id == self.index and isinstance(node.comparators[0], ast.Constant)
                and type(node.comparators[0].value) is int and 0 <= node.comparators[0].value < 2**31):  # fmt: skip
            raise Unsupported(f"the comparison `{ast.unparse(node)}` in a column loop (only `j == k`)")
        if self.builder is None:
            return _MASK, None
        column = self._splat(self.ir.Constant(self.i64, node.comparators[0].value), self.ir.VectorType(self.i64, self.lane_count))
        return _MASK, self.builder.icmp_signed("==", self.lane_index, column)

    def _as_vector(self, kind: str, value):
        if self.builder is None:
            return None
        if kind == INT:  # numba's sitofp of the literal, in every lane
            return self._splat(self.ir.Constant(self.double, float(value)))
        if kind == _MASK:  # a bool in float arithmetic is 0.0 or 1.0
            return self.builder.uitofp(value, self.vector)
        return value

    def _splat(self, scalar, kind=None):
        """``scalar`` in every lane (insertelement and a zero shuffle: LLVM's broadcast)."""
        ir, b = self.ir, self.builder
        kind = kind or self.vector
        if isinstance(scalar, ir.Constant):
            return ir.Constant(kind, [scalar.constant] * kind.count)
        undefined, zeros = ir.Constant(kind, ir.Undefined), ir.Constant(ir.VectorType(ir.IntType(32), kind.count), [0] * kind.count)
        return b.shuffle_vector(b.insert_element(undefined, scalar, ir.Constant(ir.IntType(32), 0)), undefined, zeros)


def _stores_after_definitions(body: list) -> list:
    """``body`` with each ``out[k, j] = name`` moved to just after the one assignment of ``name``.

    Nothing in a column loop reads ``out``, so a store may happen as soon as its value exists: its
    vector is then not kept (spilled) until the end of the block."""
    assigned: dict[str, int] = {}
    for statement in body:
        for target in statement.targets if isinstance(statement, ast.Assign) else ():
            if isinstance(target, ast.Name):
                assigned[target.id] = assigned.get(target.id, 0) + 1
    moved: dict[str, list] = {}
    kept = []
    for statement in body:
        value = statement.value if isinstance(statement, ast.Assign) else None
        if (isinstance(value, ast.Name) and isinstance(statement.targets[0], ast.Subscript)
                and assigned.get(value.id) == 1):  # fmt: skip
            moved.setdefault(value.id, []).append(statement)
            continue
        kept.append(statement)
    ordered = []
    for statement in kept:
        ordered.append(statement)
        target = statement.targets[0] if isinstance(statement, ast.Assign) else None
        if isinstance(target, ast.Name):
            ordered += moved.pop(target.id, [])
    for stores in moved.values():  # a store of a name the loop never assigns: where it was, at the end
        ordered += stores
    return ordered

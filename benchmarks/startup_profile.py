"""Where the seconds of a cold start go, stage by stage and kernel by kernel (the n-link chain from ``bodies:``).

    python benchmarks/startup_profile.py              # n = 10, 50 (about 1.5 min on 2 cores)
    python benchmarks/startup_profile.py --n 2,10,20

Each n runs in a fresh process on an empty cache. Stages are CPU seconds of this process
(``time.process_time``: the machine is shared, and CPU time is what other processes inflate
least): load + validate, build the symbolic system (a tree's expanded T, M and f are deferred, not built),
derive (Lagrange + the articulated-body recursion), the size budget, then the source of each
kernel (CSE and printing; *generate*, all of them again with the module written and imported, is
not in the total) and, for the two kernels numba compiles for every run, numba's
passes: *typing* (type inference), *lowering* (numba IR to LLVM IR, with LLVM's function
passes), *LLVM* (module optimisation and machine code) and *other* (bytecode analysis,
rewrites). *ops* is the kernel's arithmetic operations and calls in the generated source.
*IR translate* (the kernel's syntax tree checked and written as LLVM IR, ``codegen/llvm_kernel.py``)
and *IR LLVM* (numba's JIT codegen optimising and emitting it) are what a run pays now
(``codegen/native.py``); the numba rows are the cfunc path it replaced, for comparison.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

PROFILE_SCRIPT = r"""
import ast, inspect, json, sys, tempfile, time
from pathlib import Path
sys.path.insert(0, sys.argv[2])
from n_link_bodies import n_link_bodies_yaml
n = int(sys.argv[1])
work = Path(tempfile.mkdtemp(prefix="mechc-profile-"))
path = work / f"chain_{n}.yaml"
path.write_text(n_link_bodies_yaml(n))
row = {"n": n}

def timed(key, call):
    started = time.process_time()
    value = call()
    row[key] = time.process_time() - started
    return value

from mechc.pipeline import load_model
model = timed("load", lambda: load_model(path))
from mechc.system import build_system
system = timed("system", lambda: build_system(model))
from mechc.derive import derive
eom = timed("derive", lambda: derive(system, location=model.location))
from mechc.derive.size_budget import check_derived_size
timed("budget", lambda: check_derived_size(eom, model))
from mechc.codegen import kernels as K
from mechc.codegen.kernel_writer import KernelWriter
from mechc.codegen.observe_kernel import observe_source
from mechc.codegen.pose_kernel import body_poses_source
from mechc.codegen.rhs_kernel import rhs_source
timed("source rhs", lambda: rhs_source(eom, KernelWriter(eom)))
timed("source observe", lambda: observe_source(eom, KernelWriter(eom)))
timed("source mass_matrix", lambda: K._mass_matrix(eom, KernelWriter(eom, arrays=True)))
timed("source body_poses", lambda: body_poses_source(eom, KernelWriter(eom, arrays=True, rows=True)))
from mechc.codegen.generate import generate
compiled = timed("generate", lambda: generate(eom, model, cache_dir=work / "cache"))

from numba.core.ccallback import CFunc
from numba.core.compiler_lock import global_compiler_lock
from mechc.codegen.kernel_abi import signature_of
from mechc.codegen.scalar_typing import install
install()
from numba import cfunc
cfunc("int64(float64)")(lambda t: 0)  # numba's one-time set-up (typing and target registries), not a kernel's
for name in ("rhs", "observe"):
    function = getattr(compiled.module, name)
    row[f"ops {name}"] = sum(isinstance(node, (ast.BinOp, ast.UnaryOp, ast.Call))
                             for node in ast.walk(ast.parse(inspect.getsource(function))))
    signature = signature_of(name)
    callback = CFunc(function, (signature.args, signature.return_type), {}, {"error_model": "numpy"})
    with global_compiler_lock:
        started, wall = time.process_time(), time.perf_counter()
        result = callback._compile_uncached()
        front, wall = time.process_time() - started, time.perf_counter() - wall
        started = time.process_time()
        result.library.get_pointer_to_function(result.fndesc.llvm_cfunc_wrapper_name)  # LLVM: optimise, emit
        row[f"{name} LLVM"] = time.process_time() - started
    passes = result.metadata["pipeline_times"]["nopython"]
    # numba times its passes by the wall clock: scaled to this process's CPU seconds
    pass_time = lambda part: sum(v.run for k, v in passes.items() if part in k) * front / wall
    row[f"{name} typing"] = pass_time("type_inference")
    row[f"{name} lowering"] = pass_time("native_lowering")
    row[f"{name} other"] = front - row[f"{name} typing"] - row[f"{name} lowering"]

# What a run does now (codegen/native.py): the straight-line kernel's AST -> LLVM IR -> numba's JIT codegen.
import llvmlite.binding as ll
from numba.core.registry import cpu_target
from mechc.codegen.llvm_kernel import check, translate
from mechc.codegen.native import _function, _module_text
text = _module_text(compiled.module)
for name in ("rhs", "observe"):
    started = time.process_time()
    function = _function(text, name)
    check(function)
    ir = translate(function, f"profile_{name}")
    row[f"{name} IR translate"] = time.process_time() - started
    with global_compiler_lock:
        started = time.process_time()
        library = cpu_target.target_context.codegen().create_library(f"profile_{name}")
        library.add_llvm_module(ll.parse_assembly(ir))
        library.finalize()
        library.get_pointer_to_function(f"profile_{name}")
        row[f"{name} IR LLVM"] = time.process_time() - started
print(json.dumps(row))
"""

STAGES = ["load", "system", "derive", "budget", "source rhs", "source observe", "source mass_matrix",
          "source body_poses"]  # fmt: skip
KERNEL_PARTS = ["ops", "typing", "lowering", "LLVM", "other"]
IR_PARTS = ["IR translate", "IR LLVM"]


def profile(n: int) -> dict:
    """One chain size in a fresh process: CPU seconds per stage and per numba pass of each kernel."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-c", PROFILE_SCRIPT, str(n), str(HERE)], cwd=ROOT, env=env,
                          capture_output=True, text=True)  # fmt: skip
    if done.returncode != 0:
        raise RuntimeError(f"profile of n = {n} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def table(rows: list[dict]) -> str:
    """Stages as rows, one column per n (CPU seconds; ops as counts)."""
    lines = [f"{'CPU s':<26}" + "".join(f"{'n = ' + str(r['n']):>11}" for r in rows)]
    for stage in STAGES:
        lines.append(f"{stage:<26}" + "".join(f"{r[stage]:>11.3f}" for r in rows))
    lines.append(f"{'generate (not in total)':<26}" + "".join(f"{r['generate']:>11.3f}" for r in rows))
    for kernel in ("rhs", "observe"):
        for part in KERNEL_PARTS:
            key = f"{part} {kernel}" if part == "ops" else f"{kernel} {part}"
            form = "{:>11d}" if part == "ops" else "{:>11.3f}"
            lines.append(f"{'numba ' + key if part != 'ops' else key:<26}" + "".join(form.format(r[key]) for r in rows))
    for kernel in ("rhs", "observe"):
        for part in IR_PARTS:
            lines.append(f"{kernel + ' ' + part:<26}" + "".join(f"{r[f'{kernel} {part}']:>11.3f}" for r in rows))
    stages = [sum(r[s] for s in STAGES) for r in rows]
    numba = [sum(r[f"{k} {p}"] for k in ("rhs", "observe") for p in KERNEL_PARTS[1:]) for r in rows]
    ir = [sum(r[f"{k} {p}"] for k in ("rhs", "observe") for p in IR_PARTS) for r in rows]
    lines.append(f"{'total, kernels by IR':<26}" + "".join(f"{s + k:>11.3f}" for s, k in zip(stages, ir)))
    lines.append(f"{'total, kernels by numba':<26}" + "".join(f"{s + k:>11.3f}" for s, k in zip(stages, numba)))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", default="10,50", help="chain sizes, e.g. 2,10,20")
    args = parser.parse_args(argv)
    rows = []
    for n in [int(part) for part in args.n.split(",") if part.strip()]:
        rows.append(profile(n))
        print(f"n = {n} done", file=sys.stderr, flush=True)
    print(f"load average {os.getloadavg()[0]:.2f} (other processes inflate even CPU seconds)")
    print(table(rows))


if __name__ == "__main__":
    main()

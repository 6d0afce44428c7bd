"""CPU seconds to compile each integrator driver's C entry point on a fresh installation, with numba's split.

    python benchmarks/driver_compile.py                  # the 5 drivers, each alone, least of 1
    python benchmarks/driver_compile.py --repeat 3       # least of 3 processes per driver
    python benchmarks/driver_compile.py --shared         # also: the 5 in turn on ONE installation
    python benchmarks/driver_compile.py --drivers rk4_driver,dopri5_driver --split 12
    python benchmarks/driver_compile.py --tree /work/main   # another mechc tree (the script stays this one)

*alone*: every driver in a new process on empty ``MECHC_CACHE_DIR`` and ``NUMBA_CACHE_DIR``
directories (the first run of an installation that uses that integrator). The process imports
mechc's driver module and numba first, and runs a one-line ``njit`` function, so numba's
one-time set-up in a process (``numba_warmup.py``) is not counted; the figure is the CPU time
(``time.process_time``) of ``driver_module.entry_point("<driver>_c")``: numba compiling the
driver, its helpers and the entry, and mechc keeping its object code. *shared*: the 5 drivers
one after the other, each in a new process, on one installation (the caches kept between
them: what ``mechc check models/`` on an empty cache pays for its drivers), so a helper that
numba cached for one driver is loaded, not compiled, for the next.

The split comes from numba's compile event listener (``numba:compile``): for every function
numba compiled, the seconds inclusive of the functions it compiled while typing it, and its
own (*self*). ``*_c`` is the entry's cfunc (typing, lowering, linking every library).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DRIVERS = ("rk4_driver", "stormer_verlet_driver", "implicit_midpoint_driver", "discrete_gradient_driver",
           "dopri5_driver")  # fmt: skip

SCRIPT = r"""
import json, sys, time
import numba
from numba.core import event

@numba.njit
def warm_up(x):
    return x + 1

warm_up(1)  # numba's one-time set-up in a process, not the driver's
from mechc.simulate import driver_module

driver_module.driver_module_source()
stack, split = [], []


class Listener(event.Listener):
    def on_start(self, e):
        stack.append([e.data["dispatcher"].py_func.__name__, time.process_time(), 0.0])

    def on_end(self, e):
        name, started, children = stack.pop()
        spent = time.process_time() - started
        if stack:
            stack[-1][2] += spent
        split.append((name, spent, spent - children))


started = time.process_time()
with event.install_listener("numba:compile", Listener()):
    entry = driver_module.entry_point(sys.argv[1] + "_c")
cpu = time.process_time() - started
assert not entry.from_cache
print(json.dumps({"cpu_s": cpu, "split": split}))
"""


def compile_once(driver: str, mechc_cache: Path, numba_cache: Path, tree: Path = ROOT) -> dict:
    """One new process compiling ``driver``'s entry on the given cache directories (JSON of SCRIPT)."""
    env = dict(os.environ, MECHC_CACHE_DIR=str(mechc_cache), NUMBA_CACHE_DIR=str(numba_cache),
               PYTHONPATH=os.pathsep.join([str(tree), os.environ.get("PYTHONPATH", "")]))  # fmt: skip
    done = subprocess.run([sys.executable, "-c", SCRIPT, driver], cwd=tree, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"compiling {driver} failed:\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _split_table(split: list, top: int) -> str:
    merged: dict[str, list[float]] = {}
    for name, inclusive, own in split:
        entry = merged.setdefault(name, [0, 0.0, 0.0])
        entry[0] += 1
        entry[1] += inclusive
        entry[2] += own
    rows = sorted(merged.items(), key=lambda item: -item[1][2])[:top]
    return "\n".join(f"    {name:34s} x{count}  incl {inclusive:5.2f}  self {own:5.2f}"
                     for name, (count, inclusive, own) in rows)  # fmt: skip


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--drivers", default=",".join(DRIVERS), help="comma-separated driver names")
    parser.add_argument("--repeat", type=int, default=1, help="processes per driver alone (the least is shown)")
    parser.add_argument("--shared", action="store_true", help="also compile them in turn on one installation")
    parser.add_argument("--split", type=int, default=8, help="functions shown per driver (0: none)")
    parser.add_argument("--tree", type=Path, default=ROOT, help="the mechc tree to measure (default: this one)")
    args = parser.parse_args(argv)
    drivers = [name.strip() for name in args.drivers.split(",") if name.strip()]
    print(f"{args.tree}: load average {os.getloadavg()[0]:.2f}; CPU s of entry_point('<driver>_c') in a new process",
          file=sys.stderr)  # fmt: skip
    total = 0.0
    with tempfile.TemporaryDirectory(prefix="mechc-driver-compile-") as scratch:
        work = Path(scratch)
        print("alone (empty caches each):")
        for driver in drivers:
            runs = [compile_once(driver, work / f"{driver}{k}" / "mechc", work / f"{driver}{k}" / "numba", args.tree)
                    for k in range(args.repeat)]  # fmt: skip
            best = min(runs, key=lambda run: run["cpu_s"])
            total += best["cpu_s"]
            each = ", ".join(f"{run['cpu_s']:.2f}" for run in runs)
            print(f"  {driver:26s} {best['cpu_s']:6.2f} CPU s   (of {each})", flush=True)
            if args.split:
                print(_split_table(best["split"], args.split))
        print(f"  {'sum':26s} {total:6.2f} CPU s")
        if args.shared:
            print("shared (one installation, in turn):")
            shared_total = 0.0
            for driver in drivers:
                run = compile_once(driver, work / "shared" / "mechc", work / "shared" / "numba", args.tree)
                shared_total += run["cpu_s"]
                print(f"  {driver:26s} {run['cpu_s']:6.2f} CPU s", flush=True)
            print(f"  {'sum':26s} {shared_total:6.2f} CPU s")


if __name__ == "__main__":
    main()

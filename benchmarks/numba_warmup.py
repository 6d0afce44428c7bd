"""What a new process pays once on its first numba compiles: the set-up, and an array slice assignment.

    python benchmarks/numba_warmup.py        # 3 new processes, CPU s of each piece

Every worker of ``mechc check -j N`` on an empty cache pays these once, on its first driver
compile (``benchmarks/check_schedule.py`` measures the whole per-process warm-up). The first
``a[:] = b`` between arrays in a process makes numba generate the code of the shape-mismatch
error (``numba.np.arrayobj.raise_shape_mismatch_error``), kept in that process only; a loop
doing the same copy does not.
"""

from __future__ import annotations

import json
import subprocess
import sys

_PIECES = '''
import json, time
import numpy as np
started = time.process_time()
from numba import njit
imported = time.process_time()

@njit
def copy_loop(a, b):
    for i in range(a.size):
        a[i] = b[i]

copy_loop(np.zeros(3), np.ones(3))
loop = time.process_time()

@njit
def copy_slice(a, b):
    a[:] = b

copy_slice(np.zeros(3), np.ones(3))
first_slice = time.process_time()

@njit
def copy_slice_again(a, b):
    a[1:] = b[1:]

copy_slice_again(np.zeros(3), np.ones(3))
print(json.dumps({"import numba": imported - started, "first njit (a loop copy)": loop - imported,
                  "first slice assignment": first_slice - loop, "second slice assignment": time.process_time() - first_slice}))
'''


def main() -> None:
    runs = [json.loads(subprocess.run([sys.executable, "-c", _PIECES], capture_output=True, text=True,
                                      check=True).stdout)  # fmt: skip
            for _ in range(3)]
    for name in runs[0]:
        print(f"{name:28s} " + " ".join(f"{run[name]:5.2f}" for run in runs) + "  CPU s")


if __name__ == "__main__":
    main()

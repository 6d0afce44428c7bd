"""Size and write time of a model's recording, as ``mechc simulate`` writes it (best of N writes).

    python benchmarks/recording.py                                  # double pendulum, 10 s at 1 ms, best of 5
    python benchmarks/recording.py models/planar_manipulator.yaml --dt 0.01 --repeats 3

The run is simulated once (RK4 at the output interval); each repetition writes the whole
recording (series, layout, 3D view) to a fresh file in a temporary directory. The first write,
which pays rerun's import and first-call costs, is not counted. Prints one JSON line.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def write_as_the_cli_does(compiled, run, target: Path) -> None:
    from mechc.log import write_rrd

    if "model" in inspect.signature(write_rrd).parameters:
        write_rrd(run, target, model=compiled)
        return
    from mechc.log.rerun_bodies import body_logger  # before the model-aware writer: the CLI composed it

    inputs = {name: "inputs" for name in compiled.model.inputs}
    bodies = body_logger(compiled, run)
    write_rrd(run, target, groups=inputs or None, extra_logger=bodies, spatial=bodies is not None)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", nargs="?", default=str(ROOT / "models" / "double_pendulum.yaml"))
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    from mechc.pipeline import compile_model
    from mechc.simulate import RK4

    compiled = compile_model(args.model)
    run = compiled.simulate(duration=args.duration, dt=args.dt, integrator=RK4(step=args.dt))
    times, sizes = [], []
    with tempfile.TemporaryDirectory() as folder:
        for k in range(args.repeats + 1):
            target = Path(folder) / f"run{k}.rrd"
            started = time.perf_counter()
            write_as_the_cli_does(compiled, run, target)
            elapsed = time.perf_counter() - started
            if k:
                times.append(elapsed)
                sizes.append(target.stat().st_size)
            target.unlink()
    print(json.dumps({"model": Path(args.model).stem, "rows": len(run.times), "repeats": args.repeats,
                      "write_s_best": round(min(times), 4), "write_s_all": [round(t, 4) for t in times],
                      "size_bytes": max(sizes), "load": os.getloadavg()}))  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

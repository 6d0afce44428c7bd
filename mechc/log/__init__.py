"""Writing trajectories: rerun recordings, CSV and Parquet, always atomically.

``import mechc.log`` stays cheap: the writers are imported when first named (PEP 562
``__getattr__``), and rerun and pyarrow only when a writer is called. A run that writes
no file (``mechc simulate --no-rrd``) never loads the writers' modules (the table and 3D
layouts import symengine through ``mechc.kinematics``: ~85 ms of a 0.9 s warm start).
"""

from __future__ import annotations

from importlib import import_module

_HOMES = {
    "atomic_output": "atomic",
    "atomic_path": "atomic",
    "check_output_target": "atomic",
    "write_rrd": "rerun_log",
    "write_csv": "table",
    "write_parquet": "table",
}

__all__ = ["atomic_output", "atomic_path", "check_output_target", "write_csv", "write_parquet", "write_rrd"]


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f".{home}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

"""Writing trajectories: rerun recordings, CSV and Parquet, always atomically.

``import mechc.log`` stays cheap: rerun and pyarrow are imported by the writers
that need them, when they are called.
"""

from __future__ import annotations

from .atomic import atomic_output as atomic_output
from .atomic import atomic_path as atomic_path
from .atomic import check_output_target as check_output_target
from .rerun_log import write_rrd as write_rrd
from .table import write_csv as write_csv
from .table import write_parquet as write_parquet

__all__ = ["atomic_output", "atomic_path", "check_output_target", "write_csv", "write_parquet", "write_rrd"]

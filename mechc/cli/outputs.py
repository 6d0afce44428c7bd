"""The output files of ``mechc simulate``: chosen and checked before the run, written after it.

Checking first means a run is never computed only to find that ``--csv`` names a
directory, a symbolic link or the same file as ``--out`` (see ``mechc.log.atomic``
for what is written through, replaced or refused).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import OutputError


@dataclass(frozen=True)
class OutputTargets:
    """Where the recording, the CSV table and the Parquet table go (``None``: not written), and whether the
    tables carry the body columns (``None``: up to ``DEFAULT_BODY_LIMIT`` bodies)."""

    rrd: Path | None
    csv: Path | None
    parquet: Path | None
    body_columns: bool | None = None

    @classmethod
    def from_options(cls, model_name: str, *, out: Path | None, csv: Path | None, parquet: Path | None,
                     no_rrd: bool, body_columns: bool | None = None) -> "OutputTargets":  # fmt: skip
        rrd = None if no_rrd else (out if out is not None else Path(f"{model_name}.rrd"))
        return cls(rrd=rrd, csv=csv, parquet=parquet, body_columns=body_columns)

    @property
    def csv_to_standard_output(self) -> bool:
        from ..log.atomic import STANDARD_OUTPUT

        return self.csv is not None and str(self.csv) == STANDARD_OUTPUT

    def check(self) -> None:
        """Refuse, before the run, targets that cannot be written or that name one file twice."""
        from ..log.atomic import check_output_target, same_output_files

        named = {"--out": self.rrd, "--csv": self.csv, "--parquet": self.parquet}
        for option, path in named.items():
            if path is not None and not (option == "--csv" and self.csv_to_standard_output):
                check_output_target(path)
        paths = [path for path in named.values() if path is not None]
        clash = same_output_files(paths)
        if clash is not None:
            first, second = (next(o for o, p in named.items() if p is not None and str(p) == c) for c in clash)
            raise OutputError(
                f"{first} `{clash[0]}` and {second} `{clash[1]}` name the same file; the second would overwrite "
                f"the first. Give each output its own path."
            )

    def write(self, compiled, run) -> list[Path]:
        """Write every chosen output of ``run``; the paths written, in order."""
        from .. import log  # each writer's module imported only when it writes (``log.__getattr__``)

        written = []
        if self.rrd is not None:
            written.append(log.write_rrd(run, self.rrd, model=compiled))  # inputs, units, bodies: from the model
        if self.csv is not None:
            written.append(log.write_csv(run, self.csv, model=compiled, body_columns=self.body_columns))
        if self.parquet is not None:
            written.append(log.write_parquet(run, self.parquet, model=compiled, body_columns=self.body_columns))
        return written

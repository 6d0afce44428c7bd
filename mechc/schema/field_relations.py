"""Relations between the fields of one section that no single field's type can state.

``lagrangian``: either ``L`` or ``kinetic`` (with ``potential``), not both, and one of them
unless bodies give T. ``simulate``: the output interval ``dt`` within ``duration`` and few
enough intervals to store, and rk4's ``step`` within ``dt``. Values of the wrong type are
skipped: pydantic reports them.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import Diagnostic
from ..source import SourceDocument


def check_lagrangian_form(source: SourceDocument, energies: dict, diagnostics: list[Diagnostic]) -> None:
    if not isinstance(source.data.get("lagrangian"), dict):
        return  # pydantic reports a missing or malformed section
    given = {key for key in ("kinetic", "potential", "L") if energies.get(key) is not None}
    if "L" in given and given & {"kinetic", "potential"}:
        diagnostics.append(
            Diagnostic(
                "give either `L` or `kinetic` and `potential`, not both",
                source.key_span(("lagrangian", "L")),
                "remove `L`, or remove `kinetic` and `potential`",
            )
        )
    elif "L" not in given and "kinetic" not in given and not source.data.get("bodies"):
        what = "has a `potential` but no `kinetic`" if "potential" in given else "needs `kinetic` or `L`"
        diagnostics.append(
            Diagnostic(
                f"`lagrangian` {what}",
                source.key_span(("lagrangian",)),
                "write the kinetic energy as `kinetic:` (and `potential:`), or the Lagrangian as `L:`",
            )
        )


def check_simulation_intervals(source: SourceDocument, settings: dict, diagnostics: list[Diagnostic]) -> None:
    duration, dt, step = (positive(settings.get(key)) for key in ("duration", "dt", "step"))
    if duration is not None and dt is not None and dt > duration:
        diagnostics.append(
            Diagnostic(
                f"`dt` ({dt:g}) must not exceed `duration` ({duration:g})",
                source.span(("simulate", "dt")),
                "`dt` is the interval between logged samples: lower `dt` or raise `duration`",
            )
        )
    if duration is not None and dt is not None and not duration / dt < 2.0**62:
        diagnostics.append(
            Diagnostic(
                f"`duration`/`dt` = {duration:g}/{dt:g} = {duration / dt:.3g} output intervals, too many to store",
                source.span(("simulate", "dt")),
                "`dt` is the interval between logged samples: use a larger `dt` or a shorter `duration`",
            )
        )
    if step is not None and dt is not None and step > dt:
        diagnostics.append(
            Diagnostic(
                f"`step` ({step:g}) must not exceed `dt` ({dt:g})",
                source.span(("simulate", "step")),
                "rk4 takes at least one step per logged sample: use a `step` <= `dt`",
            )
        )


def positive(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) and value > 0 else None

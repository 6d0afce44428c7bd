"""The checks every model gets, declared or not.

- ``outcome``: the run ends as ``checks.outcome`` asks (default: it reaches its end time);
- ``finite``: every row of the state and of the observed quantities is finite;
- ``power_balance``: for a model with an energy balance, max |power_residual| (notes
  eq. 4.161) and, for a (port-)Hamiltonian model, max |power_balance_residual| (4.174) stay
  below ``checks.power_residual_below`` (default 1e-6, in the model's power unit): the
  residual is zero up to rounding and integrator error for correctly derived equations.
"""

from __future__ import annotations

import numpy as np

from ..summaries import RunData
from .check import CheckResult

FINITE_CHECK = "finite"
POWER_CHECK = "power_balance"
RESIDUALS = ("power_residual", "power_balance_residual")


def default_checks(run: RunData, state_and_observed: tuple[str, ...], power_bound: float, file: str,
                   line: int) -> list[CheckResult]:  # fmt: skip
    results = [_finite(run, state_and_observed, file, line)]
    present = [name for name in RESIDUALS if name in run.columns]
    if present:
        results.append(_power_balance(run, present, power_bound, file, line))
    return results


def _finite(run: RunData, names: tuple[str, ...], file: str, line: int) -> CheckResult:
    for name in names:
        values = np.asarray(run.columns[name])
        bad = np.flatnonzero(~np.isfinite(values))
        if len(bad):
            at = float(run.times[bad[0]])
            return CheckResult(FINITE_CHECK, False, f"`{name}` is {values[bad[0]]} at t = {at:.6g}", float("nan"),
                               "finite", at, file, line, kind="default")  # fmt: skip
    return CheckResult(FINITE_CHECK, True, f"every row of {len(names)} columns is finite", 0.0, "finite",
                       None, file, line, kind="default")  # fmt: skip


def _power_balance(run: RunData, names: list[str], bound: float, file: str, line: int) -> CheckResult:
    worst_name, worst, at = names[0], -1.0, None
    for name in names:
        values = np.abs(np.asarray(run.columns[name], dtype=float))
        if len(values) == 0:
            continue
        values = np.where(np.isfinite(values), values, np.inf)
        k = int(np.argmax(values))
        if values[k] > worst:
            worst_name, worst, at = name, float(values[k]), float(run.times[k])
    passed = 0 <= worst <= bound
    where = f" at t = {at:.6g}" if at is not None else ""
    return CheckResult(POWER_CHECK, passed, f"max |{worst_name}| = {worst:.3g}{where}; bound <= {bound:.3g}",
                       worst, f"<= {bound:.3g}", at, file, line, kind="default")  # fmt: skip

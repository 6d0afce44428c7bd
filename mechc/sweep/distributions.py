"""The named distributions of a sweep's random draws: how each is drawn and its inverse CDF.

With u uniform on (0, 1) and Φ⁻¹ the standard normal quantile:

    uniform: [a, b]                         x = a + (b − a) u
    normal: [μ, σ]                          x = μ + σ Φ⁻¹(u)
    lognormal: [μ, σ]                       x = exp(μ + σ Φ⁻¹(u))      (μ, σ of ln x)
    truncated_normal: [μ, σ, low, high]     x = μ + σ Φ⁻¹(Φ(α) + (Φ(β) − Φ(α)) u),
                                            α = (low − μ)/σ, β = (high − μ)/σ

Every draw goes through the inverse CDF of one uniform number, so a random draw and a
Latin-hypercube stratum use the same transform. The argument rules (σ > 0, a < b,
low < high with mass between them) are checked in pure Python at validation
(:func:`argument_problem`); :func:`quantile` runs when a sweep is planned. Φ⁻¹ is the
standard library's ``statistics.NormalDist.inv_cdf`` (Wichura's AS241, full double
precision; about 0.5 µs a value, so a million draws take half a second) and Φ is
½ erfc(−x/√2): no scipy at run time.
"""

from __future__ import annotations

import functools
import math
import statistics
from collections.abc import Sequence

DISTRIBUTIONS: dict[str, tuple[str, ...]] = {
    "uniform": ("low", "high"),
    "normal": ("mean", "std"),
    "lognormal": ("mu", "sigma"),
    "truncated_normal": ("mean", "std", "low", "high"),
}
"""Each distribution's arguments, in the order they are written: ``normal: [9.81, 0.01]``."""

_TAIL_SIGMAS = 37.0  # Φ(−37.5) underflows float64: a truncation wholly beyond this has no mass to draw from


def argument_problem(name: str, arguments: Sequence[float]) -> str | None:
    """What is wrong with the arguments of distribution ``name`` (numbers already checked), or None."""
    expected = DISTRIBUTIONS[name]
    if len(arguments) != len(expected):
        return f"`{name}` takes {len(expected)} arguments [{', '.join(expected)}]; got {len(arguments)}"
    values = dict(zip(expected, arguments))
    if name == "uniform" and not values["low"] < values["high"]:
        return f"`uniform` needs low < high; got [{values['low']:g}, {values['high']:g}]"
    spread = values.get("std", values.get("sigma"))
    if spread is not None and not spread > 0:
        return f"`{name}` needs a positive {expected[1]}; got {spread:g}"
    if name == "truncated_normal":
        low, high, mean, std = values["low"], values["high"], values["mean"], values["std"]
        if not low < high:
            return f"`truncated_normal` needs low < high; got low={low:g}, high={high:g}"
        if (low - mean) / std > _TAIL_SIGMAS or (high - mean) / std < -_TAIL_SIGMAS:
            return f"`truncated_normal` has no probability between low={low:g} and high={high:g} (beyond 37 std)"
    return None


def quantile(name: str, arguments: Sequence[float], u):
    """The inverse CDF of distribution ``name`` at the uniform numbers ``u`` (a numpy array in (0, 1))."""
    import numpy as np

    u = np.asarray(u, dtype=np.float64)
    if name == "uniform":
        low, high = arguments
        return low + (high - low) * u
    if name == "normal":
        mean, std = arguments
        return mean + std * ndtri(u)
    if name == "lognormal":
        mu, sigma = arguments
        return np.exp(mu + sigma * ndtri(u))
    if name == "truncated_normal":
        mean, std, low, high = arguments
        below, above = ndtr((low - mean) / std), ndtr((high - mean) / std)
        return np.clip(mean + std * ndtri(below + (above - below) * u), low, high)
    raise KeyError(f"unknown distribution `{name}`")  # pragma: no cover - names are checked at validation


def ndtri(u):
    """Φ⁻¹(u) elementwise, u in (0, 1)."""
    import numpy as np

    return _inverse_normal()(np.asarray(u, dtype=np.float64)).astype(np.float64)


def ndtr(x: float) -> float:
    """Φ(x) = ½ erfc(−x/√2) (accurate in both tails)."""
    return 0.5 * math.erfc(-x / math.sqrt(2.0))


@functools.cache
def _inverse_normal():
    import numpy as np

    return np.frompyfunc(statistics.NormalDist().inv_cdf, 1, 1)


def is_finite_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)

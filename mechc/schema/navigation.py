"""Cross-reference pass of ``navigation``: a NED world needs bodies, tracked bodies that exist, gravity down.

A ``vehicle:`` is already in NED (its states x, y, z): it is the one tracked body, named ``vehicle``, and
``navigation: bodies:`` is refused with it.

With a geodetic origin the world frame of ``bodies`` is North-East-Down (notes §2.17): z points down, so
gravity, when given, must point along +z (``[0, 0, g]``); a gravity with an upward z component is the
z-up habit of other models and is refused where it is written. Tracked bodies default to every body on a
free joint; a model without one must name them.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import Diagnostic
from .expressions import ExpressionReader
from .initial_values import default_parameter_values, evaluated
from .names import did_you_mean


@dataclass(frozen=True)
class Navigation:
    """The validated section: the origin (degrees, metres) and the tracked bodies."""

    latitude: float
    longitude: float
    height: float
    bodies: tuple[str, ...]


def read_navigation(reader: ExpressionReader, mechanism) -> Navigation | None:
    source = reader.source
    data = source.data.get("navigation")
    if not isinstance(data, dict) or not isinstance(data.get("origin"), dict):
        return None  # absent, or pydantic reports it
    origin = data["origin"]
    numbers = [origin.get(k, 0.0) for k in ("latitude", "longitude", "height")]
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in numbers):
        return None  # pydantic reports it
    if isinstance(source.data.get("vehicle"), dict):  # the vehicle is the tracked body, its η is NED
        if data.get("bodies") is not None:
            reader.diagnostics.append(Diagnostic(
                "`navigation: bodies:` names bodies of `bodies:`, and a `vehicle:` model has none",
                source.key_span(("navigation", "bodies")),
                "remove `bodies:` from `navigation`; the vehicle itself is tracked (`vehicle.latitude` ...)"))
            return None
        return Navigation(float(numbers[0]), float(numbers[1]), float(numbers[2]), ("vehicle",))
    bodies_data = source.data.get("bodies")
    if not isinstance(bodies_data, dict) or not bodies_data:
        reader.diagnostics.append(Diagnostic("`navigation` places the world frame of `bodies`, and there are none",
                                             source.key_span(("navigation",)),
                                             "describe the vehicle under `bodies:` with a free joint"))  # fmt: skip
        return None
    tracked = data.get("bodies")
    if tracked is None:
        tracked = [name for name, spec in bodies_data.items()
                   if isinstance(spec, dict) and isinstance(spec.get("joint"), dict)
                   and spec["joint"].get("type") == "free"]  # fmt: skip
        if not tracked:
            reader.diagnostics.append(Diagnostic(
                "`navigation` tracks the bodies on a free joint, and no body has one",
                source.key_span(("navigation",)), "name the tracked bodies: `bodies: [hull]`"))  # fmt: skip
            return None
    elif isinstance(tracked, list):
        for k, name in enumerate(tracked):
            if isinstance(name, str) and name not in bodies_data:
                hint = did_you_mean(name, list(bodies_data)) or "the bodies are " + ", ".join(f"`{b}`" for b in bodies_data)
                reader.diagnostics.append(Diagnostic(f"unknown body `{name}`", source.span(("navigation", "bodies", k)),
                                                     hint))  # fmt: skip
                return None
    else:
        return None
    _refuse_upward_gravity(reader, mechanism)
    return Navigation(float(numbers[0]), float(numbers[1]), float(numbers[2]), tuple(tracked))


def _refuse_upward_gravity(reader: ExpressionReader, mechanism) -> None:
    if mechanism is None or mechanism.gravity is None:
        return
    defaults = default_parameter_values(reader.source.data)
    try:
        g = [evaluated(e, defaults) for e in mechanism.gravity]
    except (KeyError, ValueError):
        return
    horizontal = max(abs(g[0]), abs(g[1]))
    if g[2] < 0 or (horizontal > abs(g[2]) and horizontal > 0):
        reader.diagnostics.append(Diagnostic(
            f"with `navigation` the world is North-East-Down (z points down), but gravity is "
            f"[{g[0]:g}, {g[1]:g}, {g[2]:g}] at the default parameters", reader.source.span(("gravity",)),
            "gravity points down, along +z: write `gravity: [0, 0, g]`"))  # fmt: skip

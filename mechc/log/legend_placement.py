"""Where a plot's legend goes so that it hides no data: the emptiest corner, else room made above the data.

The legend is a box of ``LEGEND_PADDING + LEGEND_ROW · n`` pixels by ``LEGEND_SWATCH + LEGEND_CHAR · (longest
label)`` in a plot of the size the default layout gives a panel. Samples are mapped into the unit square of the plot
(time over the run, value over the automatic range: data minimum to maximum with ``AUTO_MARGIN`` on each side);
the first corner (top left, top right, bottom left, bottom right) whose legend box no line between two samples
enters takes the legend. When every corner is crossed, the value axis gets room above the data as tall as the
legend, which then sits top left.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LEGEND_ROW = 23.0  # px per series (measured in the web viewer)
LEGEND_PADDING = 10.0
LEGEND_CHAR = 7.0  # px per label character
LEGEND_SWATCH = 32.0
AUTO_MARGIN = 0.05  # of the data span, on each side of the automatic value range
SAMPLES = 4000  # rows looked at per series (evenly spaced)
CORNERS = ("LeftTop", "RightTop", "LeftBottom", "RightBottom")


@dataclass(frozen=True)
class LegendPlacement:
    corner: str  # one of CORNERS (rerun's Corner2D names)
    value_range: tuple[float, float] | None  # the value axis range that makes room, or None (automatic)


def place_legend(
    times: np.ndarray, columns: list[np.ndarray], labels: list[str], *, width: float, height: float
) -> LegendPlacement:
    """The corner (and, if needed, the value range) for a legend of ``labels`` over ``columns`` against ``times``."""
    box_w = min(1.0, (LEGEND_SWATCH + LEGEND_CHAR * max((len(s) for s in labels), default=1)) / max(width, 1.0))
    box_h = min(0.9, (LEGEND_PADDING + LEGEND_ROW * len(labels)) / max(height, 1.0))
    times = np.asarray(times, dtype=np.float64)
    if times.size == 0 or not columns:
        return LegendPlacement("LeftTop", None)
    pick = np.unique(np.linspace(0, times.size - 1, min(SAMPLES, times.size)).astype(np.int64))
    values = np.stack([np.asarray(c, dtype=np.float64)[pick] for c in columns])
    finite = np.isfinite(values)
    if not finite.any():
        return LegendPlacement("LeftTop", None)
    low, high = float(values[finite].min()), float(values[finite].max())
    span = high - low if high > low else max(abs(high), 1.0)
    bottom, top = low - AUTO_MARGIN * span, high + AUTO_MARGIN * span
    t0, t1 = float(times[0]), float(times[-1])
    u = (times[pick] - t0) / (t1 - t0 if t1 > t0 else 1.0)
    v = (values - bottom) / (top - bottom)
    for corner in CORNERS:
        left, right = (0.0, box_w) if corner.startswith("Left") else (1.0 - box_w, 1.0)
        low_v, high_v = (1.0 - box_h, 1.0) if corner.endswith("Top") else (0.0, box_h)
        if not _crosses(u, v, left, right, low_v, high_v):
            return LegendPlacement(corner, None)
    # Room above the data: the legend's share of the plot height is left empty at the top.
    room = box_h / (1 - box_h) * (top - bottom)
    return LegendPlacement("LeftTop", (bottom, top + room))


def _crosses(u: np.ndarray, v: np.ndarray, left: float, right: float, low: float, high: float) -> bool:
    """Whether a line through consecutive samples (u, v[k]) may enter the box (by the segments' bounding boxes)."""
    if u.size == 1:
        inside = (left <= u[0] <= right) & (low <= v[:, 0]) & (v[:, 0] <= high)
        return bool(np.any(inside))
    u0, u1 = u[:-1], u[1:]
    near = (np.minimum(u0, u1) <= right) & (np.maximum(u0, u1) >= left)
    a, b = v[:, :-1][:, near], v[:, 1:][:, near]
    finite = np.isfinite(a) & np.isfinite(b)
    enters = (np.fmin(a, b) <= high) & (np.fmax(a, b) >= low) & finite
    return bool(np.any(enters))

"""Where a plot's legend goes so that it hides no data: the emptiest corner, else room made above the data.

The legend is a box of ``LEGEND_PADDING + LEGEND_ROW · n`` pixels by ``LEGEND_SWATCH + LEGEND_CHAR · (longest
label)`` in a plot of the size the default layout gives a panel. In the unit square of the plot (time over the
run, value over the automatic range: data minimum to maximum with ``AUTO_MARGIN`` on each side) a corner's box
is free when no line enters it: the lines are straight between rows, so over the rows whose times fall in the
box's width (and the one row beyond) the values must all stay below a top box or above a bottom one. The first
free corner (top left, top right, bottom left, bottom right) takes the legend; when none is, the value axis
gets room above the data as tall as the legend, which then sits top left.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LEGEND_ROW = 23.0  # px per series (measured in the web viewer)
LEGEND_PADDING = 10.0
LEGEND_CHAR = 7.0  # px per label character
LEGEND_SWATCH = 32.0
AUTO_MARGIN = 0.05  # of the data span, on each side of the automatic value range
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
    values = np.stack([np.asarray(c, dtype=np.float64) for c in columns])
    finite = np.isfinite(values)
    if not finite.any():
        return LegendPlacement("LeftTop", None)
    low, high = float(values[finite].min()), float(values[finite].max())
    span = high - low if high > low else max(abs(high), 1.0)
    bottom, top = low - AUTO_MARGIN * span, high + AUTO_MARGIN * span
    t0, t1 = float(times[0]), float(times[-1])
    duration = t1 - t0 if t1 > t0 else 1.0
    left_end = int(np.searchsorted(times, t0 + box_w * duration, side="right")) + 1  # rows [0, left_end)
    right_start = max(int(np.searchsorted(times, t1 - box_w * duration, side="left")) - 1, 0)
    windows = {"Left": values[:, :left_end], "Right": values[:, right_start:]}
    for corner in CORNERS:
        side = "Left" if corner.startswith("Left") else "Right"
        window = windows[side]
        window = window[np.isfinite(window)]
        if window.size == 0:
            return LegendPlacement(corner, None)
        if corner.endswith("Top") and (window.max() - bottom) / (top - bottom) < 1 - box_h:
            return LegendPlacement(corner, None)
        if corner.endswith("Bottom") and (window.min() - bottom) / (top - bottom) > box_h:
            return LegendPlacement(corner, None)
    # Room above the data: the legend's share of the plot height is left empty at the top.
    room = box_h / (1 - box_h) * (top - bottom)
    return LegendPlacement("LeftTop", (bottom, top + room))

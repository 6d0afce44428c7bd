"""Deterministic colours of a recording: one hue per body (or per named point group), shades within it.

Hues come from a fixed qualitative palette (matplotlib's ``tab10``, readable on the viewer's
light and dark backgrounds). Owner ``k`` (bodies in the model's order, then other owners in
order of first appearance) takes ``PALETTE[k]``; a series without an owner takes the first
palette colour no owner uses, so that no quantity borrows a body's colour. The ``n`` series of
one owner inside one panel get ``n`` shades of its hue, from darker to lighter, so they stay
distinguishable while reading as one thing. Several points on one body take turns of the body's hue
(±``POINT_TURN`` degrees, then twice that ...), so that each point's path and components have their own.
"""

from __future__ import annotations

import colorsys

Colour = tuple[int, int, int]

PALETTE: tuple[Colour, ...] = (
    (31, 119, 180),  # blue
    (255, 127, 14),  # orange
    (44, 160, 44),  # green
    (214, 39, 40),  # red
    (148, 103, 189),  # purple
    (140, 86, 75),  # brown
    (227, 119, 194),  # pink
    (23, 190, 207),  # cyan
    (188, 189, 34),  # olive
    (127, 127, 127),  # grey
)
POINT_TURN = 40.0  # degrees of hue between the points of one body
SHADE_SPAN = 0.45  # the darkest shade keeps 55 % of the hue, the lightest mixes 45 % of white in


def owner_hue(index: int) -> Colour:
    """The hue of the ``index``-th owner (a body, or a group of outputs such as ``bob1_*``)."""
    return PALETTE[index % len(PALETTE)]


def free_colours(owner_count: int) -> tuple[Colour, ...]:
    """The palette colours no owner takes (all of them again when owners use every colour)."""
    rest = PALETTE[owner_count:] if owner_count < len(PALETTE) else ()
    return rest or PALETTE


def shade(colour: Colour, index: int, count: int) -> Colour:
    """The ``index``-th of ``count`` shades of ``colour``: darker first, the hue itself in the middle."""
    if count <= 1:
        return colour
    position = 2 * index / (count - 1) - 1  # -1 darkest .. +1 lightest
    if position < 0:
        factor = 1 + SHADE_SPAN * position
        return tuple(round(c * factor) for c in colour)  # type: ignore[return-value]
    return tuple(round(c + (255 - c) * SHADE_SPAN * position) for c in colour)  # type: ignore[return-value]


def point_turn(index: int) -> float:
    """0, +1, −1, +2, −2 ... times POINT_TURN degrees for the points of one body in order."""
    step = (index + 1) // 2
    return POINT_TURN * step * (1 if index % 2 else -1)


def turned(colour: Colour, degrees: float) -> Colour:
    """``colour`` with its hue turned by ``degrees`` (lightness and saturation kept)."""
    h, l, s = colorsys.rgb_to_hls(*(c / 255 for c in colour))
    r, g, b = colorsys.hls_to_rgb((h + degrees / 360) % 1.0, l, s)
    return (round(r * 255), round(g * 255), round(b * 255))

"""``body_poses(ts, xs, p, out)``: the world pose of every body at every stored row (for the 3D view).

out[k, b, :3] is the origin r of body b and out[k, b, 3:] its world rotation R, row by row
(u^world = R u^body, eq. 2.63). Plain numpy over all rows, like ``observe_all``: it runs
once after the simulation, so it costs no JIT time.
"""

from __future__ import annotations


def body_poses_source(eom, writer) -> str:
    """``BODY_NAMES`` and, when the model has bodies, the ``body_poses`` kernel."""
    names = tuple(eom.body_poses)
    header = f"BODY_NAMES = {names!r}"
    if not names:
        return header
    expressions = []
    for rotation, origin in eom.body_poses.values():
        expressions += list(origin) + [rotation[i][j] for i in range(3) for j in range(3)]
    lines, results = writer.body(expressions)
    body = list(lines)
    for b in range(len(names)):
        body += [f"    out[:, {b}, {k}] = {results[12 * b + k]}" for k in range(12)]
    indented = ['    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):'] + ["    " + s for s in body]
    doc = '    """World origin and rotation (row-major) of each body in BODY_NAMES at every row."""'
    return "\n".join([header, "", "", "def body_poses(ts, xs, p, out):", doc, *indented, "    return None"])

"""Opt-in: a recording rendered in rerun's web viewer (headless Chromium) shows bodies and curves in every panel.

Skipped where Chromium (or websockets / Pillow) is missing, as in CI. It renders the planar manipulator with
``scripts/render_recordings.py`` at 1920 x 1080 and fails when the 3D view or any plot panel is empty: the
middle of each panel must hold coloured pixels (saturation above ``COLOURED``), which only the drawn bodies,
paths and series give; the viewer's chrome, grid lines and labels are grey. Takes one to three minutes.
"""

from __future__ import annotations

import importlib.util
import io
import shutil
import sys

import numpy as np
import pytest

from mechc.log import write_rrd
from mechc.log.model_facts import model_facts
from mechc.log.rerun_log import PLOT_SHARE, panel_rows
from mechc.log.series_layout import panels

from .conftest import ROOT

pytest.importorskip("websockets")
Image = pytest.importorskip("PIL.Image")
if not any(shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")):
    pytest.skip("Chromium is not installed (apt-get install chromium fonts-dejavu-core)", allow_module_level=True)

COLOURED = 60  # max(R, G, B) - min(R, G, B) of a drawn line or body; grey chrome is below 20
MIN_SHARE_3D = 0.01  # of the middle of the 3D view
MIN_SHARE_PLOT = 0.003  # of the middle of a plot panel (two thin curves fill about 1-3 %)
TOP_BAR, TIME_PANEL = 36, 44  # px of the viewer's top bar and collapsed time panel at 1920 x 1080


def _renderer():
    spec = importlib.util.spec_from_file_location("render_recordings", ROOT / "scripts" / "render_recordings.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def _coloured_share(pixels: np.ndarray) -> float:
    spread = pixels.max(axis=-1).astype(int) - pixels.min(axis=-1).astype(int)
    return float(np.mean(spread > COLOURED))


def _middle(image: np.ndarray, left: float, top: float, right: float, bottom: float) -> np.ndarray:
    """The central 60 % of a panel (its title bar, axis labels and legend corners left out)."""
    w, h = right - left, bottom - top
    return image[int(top + 0.2 * h): int(bottom - 0.2 * h), int(left + 0.2 * w): int(right - 0.2 * w)]


def test_rendered_recording_shows_the_bodies_and_every_panel(compiled_models, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    compiled = compiled_models("planar_manipulator")
    run = compiled.simulate(duration=2.0)
    path = write_rrd(run, tmp_path / "arm.rrd", model=compiled)
    png = _renderer().render(path, width=1920, height=1080)
    assert png is not None, "the web viewer did not show the recording"
    (tmp_path / "arm.png").write_bytes(png)
    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
    height, width, _ = image.shape
    split = width * (1 - PLOT_SHARE)
    body = height - TOP_BAR - TIME_PANEL
    three_d = _middle(image, 0, TOP_BAR, split, TOP_BAR + 0.6 * body)
    assert _coloured_share(three_d) > MIN_SHARE_3D, f"the 3D view is empty (see {tmp_path / 'arm.png'})"
    layout = panels(run.state_names, run.observed_names, model_facts(compiled))
    rows = panel_rows(len(layout))
    k = 0
    for r, count in enumerate(rows):
        top = TOP_BAR + r * body / len(rows)
        for c in range(count):
            left = split + c * (width - split) / count
            cell = _middle(image, left, top, left + (width - split) / count, top + body / len(rows))
            share = _coloured_share(cell)
            assert share > MIN_SHARE_PLOT, f"panel `{layout[k].title}` is empty ({share:.4f}; see {tmp_path})"
            k += 1
    assert k == len(layout)

"""The README's pictures exist, are small, and are the ones scripts/render_recordings.py regenerates."""

from __future__ import annotations

import re
import struct

from .conftest import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")
MAX_BYTES = 300_000  # each picture is read by everyone who opens the repository page


def test_readme_pictures_exist_and_are_small_pngs():
    pictures = re.findall(r"!\[[^\]]*\]\((docs/images/[^)]+)\)", README)
    assert len(pictures) >= 2
    for picture in pictures:
        data = (ROOT / picture).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", picture
        width, height = struct.unpack(">II", data[16:24])
        assert width >= 1000 and height >= 500, (picture, width, height)
        assert len(data) < MAX_BYTES, (picture, len(data))


def test_the_render_script_makes_the_readme_pictures():
    script = (ROOT / "scripts" / "render_recordings.py").read_text(encoding="utf-8")
    block = script[script.index("README_PICTURES = ("): script.index("\n)\n", script.index("README_PICTURES = ("))]
    made = re.findall(r'"([a-z_]+\.png)"', block)
    shown = {p.rsplit("/", 1)[-1] for p in re.findall(r"\((docs/images/[^)]+)\)", README)}
    assert set(made) == shown
    for model in re.findall(r'"(models/[a-z_]+\.yaml)"', block):
        assert (ROOT / model).is_file(), model

"""Render rerun recordings to PNG as a person sees them: rerun's web viewer in headless Chromium.

    python scripts/render_recordings.py                      # the README pictures, into docs/images/
    python scripts/render_recordings.py run.rrd --out shots  # any recording (or model file) you choose
    python scripts/render_recordings.py models/pendulum.yaml --when 2.5 --width 1600 --height 900

A model file (``.yaml``) is simulated first with its own settings and written as the CLI writes it.
Each recording is served by the real ``rerun`` binary of the installed ``rerun-sdk``
(``--serve-web``, on free local ports), opened in Chromium (``--headless=new``, software WebGL2)
driven over the DevTools protocol, and captured once the picture has stopped changing.
``--when`` moves the time cursor (seconds of ``sim_time``) before the capture.

Needs ``chromium`` (``apt-get install chromium fonts-dejavu-core``), ``websockets`` and Pillow;
both processes are stopped by their process ids when done.
"""

from __future__ import annotations

import argparse
import base64
import io
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# The README pictures: (model, png name, time of the still in seconds).
README_PICTURES = (
    ("models/double_pendulum_bodies.yaml", "double_pendulum_bodies.png", 2.5),
    ("models/spherical_pendulum.yaml", "spherical_pendulum.png", 3.0),
    ("models/pendulum_cartesian.yaml", "pendulum_cartesian.png", 2.0),
)
LOAD_TIMEOUT = 240.0  # s; a few MB load in ~30 s under software rendering on 2 shared cores
SETTLE_INTERVAL = 4.0  # s between two captures that must agree before a picture counts as drawn
DRAWN_DOMINANT_SHARE = 0.65  # a capture whose most common grey covers more is still loading
README_WIDTH = 1280  # px; README pictures are scaled to this width and palette-quantised (< 300 KB)


@dataclass(frozen=True)
class Viewer:
    """A running headless Chromium with remote debugging; one page is driven at a time."""

    process: subprocess.Popen
    port: int
    profile: str

    def page_socket_url(self) -> str:
        deadline = time.monotonic() + 30
        while True:
            try:
                targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json", timeout=5))
                return next(t for t in targets if t["type"] == "page")["webSocketDebuggerUrl"]
            except (OSError, StopIteration, ValueError):
                if time.monotonic() > deadline:
                    raise RuntimeError("Chromium's DevTools endpoint did not answer within 30 s") from None
                time.sleep(0.5)


def chromium_executable() -> str | None:
    """The Chromium (or Chrome) on PATH, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        found = shutil.which(name)
        if found:
            return found
    return None


def rerun_executable() -> str:
    """The real viewer binary inside rerun-sdk (the ``rerun`` script on PATH is a Python shim)."""
    import rerun_cli

    return str(Path(rerun_cli.__file__).parent / "rerun")


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_chromium(width: int, height: int) -> Viewer:
    executable = chromium_executable()
    if executable is None:
        raise RuntimeError("no chromium on PATH: apt-get install -y chromium fonts-dejavu-core")
    port, profile = free_port(), tempfile.mkdtemp(prefix="mechc-chromium-")
    process = subprocess.Popen(
        [executable, "--headless=new", "--no-sandbox", f"--remote-debugging-port={port}",
         "--remote-debugging-address=127.0.0.1", f"--user-data-dir={profile}", f"--window-size={width},{height}",
         "--no-first-run", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
         "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    return Viewer(process, port, profile)


def stop(process: subprocess.Popen) -> None:
    """Stop one process we started, by its id."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=10)


class _DevTools:
    """The DevTools protocol over one page's websocket: request, wait for the reply with its id."""

    def __init__(self, socket):
        self.socket, self.next_id = socket, 0

    def send(self, method: str, params: dict | None = None, *, wait: bool = True) -> dict:
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params or {}}))
        while wait:
            message = json.loads(self.socket.recv(timeout=180))
            if message.get("id") == self.next_id:
                return message
        return {}

    def screenshot(self) -> bytes:
        return base64.b64decode(self.send("Page.captureScreenshot", {"format": "png"})["result"]["data"])


def capture(recording: Path, *, viewer: Viewer, width: int, height: int, when: float | None = None,
            timeout: float = LOAD_TIMEOUT) -> bytes:  # fmt: skip
    """PNG bytes of ``recording`` in the web viewer once two captures ``SETTLE_INTERVAL`` apart agree."""
    web_port, grpc_port = free_port(), free_port()
    server = subprocess.Popen(
        [rerun_executable(), str(recording), "--serve-web", "--bind", "127.0.0.1",
         "--web-viewer-port", str(web_port), "--port", str(grpc_port)],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        env={**os.environ, "XDG_CONFIG_HOME": tempfile.mkdtemp(prefix="mechc-rerun-config-")},
    )  # fmt: skip
    try:
        _wait_for_port(web_port, 30)
        source = f"rerun+http://127.0.0.1:{grpc_port}/proxy"
        url = f"http://127.0.0.1:{web_port}/?url={urllib.parse.quote(source, safe='')}"
        from websockets.sync.client import connect

        with connect(viewer.page_socket_url(), max_size=None, open_timeout=30) as socket:
            page = _DevTools(socket)
            page.send("Emulation.setDeviceMetricsOverride",
                      {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})  # fmt: skip
            page.send("Page.navigate", {"url": url})
            try:
                png = _settled(page, timeout)
                if when is None or not _looks_drawn(png):
                    return png
                _move_time_cursor(page, png, when / end_time(recording))
                return _settled(page, timeout)
            finally:
                page.send("Page.navigate", {"url": "about:blank"})
    finally:
        stop(server)


def end_time(recording: Path) -> float:
    """The last ``sim_time`` of a mechc recording: the time of its ``/outcome`` entry (seconds)."""
    import pyarrow as pa
    from rerun.chunk import RrdReader

    chunks = RrdReader(recording).stream().filter(content="/outcome").to_chunks()
    times = [t for c in chunks for t in pa.Table.from_batches([c.to_record_batch()])["sim_time"].cast(pa.int64())
             .to_pylist() if t is not None]  # fmt: skip
    return max(times) / 1e9 if times else 1.0


def _move_time_cursor(page: _DevTools, png: bytes, fraction: float) -> None:
    """Click the time bar of the collapsed time panel at ``fraction`` of the run (the recipe's mouse click)."""
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("L")
    width, height = image.size
    pixels = image.load()
    best = (0, 0, 0, 0)  # run length, y, x0, x1 of the longest dark horizontal run near the bottom
    for y in range(height - 60, height):
        x = 0
        while x < width:
            if pixels[x, y] < 80:
                start = x
                while x < width and pixels[x, y] < 80:
                    x += 1
                best = max(best, (x - start, y, start, x - 1))
            x += 1
    length, y, x0, x1 = best
    if length < width // 4:
        raise RuntimeError("no time bar found at the bottom of the viewer")
    x = x0 + min(max(fraction, 0.0), 1.0) * (x1 - x0)
    for kind in ("mousePressed", "mouseReleased"):  # under 0.8 s apart: a click, not a drag
        page.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1},
                  wait=False)  # fmt: skip


def _wait_for_port(port: int, seconds: float) -> None:
    deadline = time.monotonic() + seconds
    while True:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        if time.monotonic() > deadline:
            raise RuntimeError(f"the rerun web server did not listen on port {port} within {seconds:g} s")
        time.sleep(0.3)


def _settled(page: _DevTools, timeout: float) -> bytes:
    """The first capture equal to the one before it (the viewer has loaded and drawn everything)."""
    deadline = time.monotonic() + timeout
    time.sleep(10)
    previous = page.screenshot()
    while time.monotonic() < deadline:
        time.sleep(SETTLE_INTERVAL)
        current = page.screenshot()
        if current == previous and _looks_drawn(current):
            return current
        previous = current
    return previous


def _looks_drawn(png: bytes) -> bool:
    """A recording on screen, not the loading or welcome page (those are ~80 % one colour; a layout ~45 %)."""
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("L").resize((192, 108))
    histogram = image.histogram()
    return max(histogram) / sum(histogram) < DRAWN_DOMINANT_SHARE


def shrink_for_readme(png: bytes, width: int = README_WIDTH) -> bytes:
    """Scaled to ``width`` and quantised to a 256-colour palette: a UI screenshot well under 300 KB."""
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("RGB")
    height = round(image.height * width / image.width)
    image = image.resize((width, height), Image.LANCZOS).quantize(colors=256, method=Image.Quantize.MEDIANCUT)
    out = io.BytesIO()
    image.save(out, format="PNG", optimize=True)
    return out.getvalue()


def recording_of(source: Path, workdir: Path) -> Path:
    """``source`` itself when it is an ``.rrd``; for a model file, the recording ``mechc simulate`` writes."""
    if source.suffix == ".rrd":
        return source
    target = workdir / f"{source.stem}.rrd"
    subprocess.run([sys.executable, "-m", "mechc", "simulate", str(source), "--out", str(target), "--quiet"],
                   check=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                   stdout=subprocess.DEVNULL)  # fmt: skip
    return target


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sources", nargs="*", type=Path, help="recordings (.rrd) or model files; default: the README set")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images", help="folder of the PNGs")
    parser.add_argument("--when", type=float, default=None, help="sim_time of the still, in seconds")
    parser.add_argument("--width", type=int, default=1920)
    parser.add_argument("--height", type=int, default=1080)
    parser.add_argument("--full-size", action="store_true", help="keep the capture as it is (README pictures are shrunk)")
    args = parser.parse_args(argv)
    if args.sources:
        jobs = [(source, f"{source.stem}.png", args.when) for source in args.sources]
    else:
        jobs = [(ROOT / model, name, when) for model, name, when in README_PICTURES]
    args.out.mkdir(parents=True, exist_ok=True)
    failed = 0
    with tempfile.TemporaryDirectory(prefix="mechc-render-") as workdir:
        for source, name, when in jobs:
            started = time.monotonic()
            png = render(recording_of(source, Path(workdir)), width=args.width, height=args.height, when=when)
            if png is None:
                print(f"{source}: the viewer did not show the recording within {LOAD_TIMEOUT:g} s", file=sys.stderr)
                failed += 1
                continue
            png = png if args.full_size else shrink_for_readme(png)
            (args.out / name).write_bytes(png)
            print(f"{args.out / name}: {len(png) / 1e3:.0f} kB in {time.monotonic() - started:.0f} s")
    return 1 if failed else 0


def render(recording: Path, *, width: int = 1920, height: int = 1080, when: float | None = None,
           timeout: float = LOAD_TIMEOUT) -> bytes | None:  # fmt: skip
    """PNG bytes of ``recording`` as the web viewer shows it, or None when it never finished loading.

    A fresh Chromium (and profile) per recording: the viewer keeps state between pages of one profile.
    """
    viewer = start_chromium(width, height)
    try:
        png = capture(recording, viewer=viewer, width=width, height=height, when=when, timeout=timeout)
        return png if _looks_drawn(png) else None
    finally:
        stop(viewer.process)
        shutil.rmtree(viewer.profile, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())

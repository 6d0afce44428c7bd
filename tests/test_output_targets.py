"""Output targets of ``mechc simulate``: checked before the run, never a device or link replaced.

Standard output with ``--csv -``, one file named twice, links and devices, and SIGTERM
while a file is being written (no temporary file may stay behind).
"""

from __future__ import annotations

import io
import os
import signal
import stat
import subprocess
import sys
import time

import numpy as np
import pytest
from typer.testing import CliRunner

from mechc.cli import app

from .conftest import MODELS, ROOT

runner = CliRunner()
PENDULUM = MODELS / "pendulum.yaml"


def _simulate(*args):
    result = runner.invoke(app, ["simulate", str(PENDULUM), *[str(a) for a in args], "-q"], catch_exceptions=False)
    assert "Traceback" not in result.output
    return result


def _environment() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _leftovers(directory):
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_csv_dash_is_standard_output_and_the_messages_go_to_standard_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "mechc", "simulate", str(PENDULUM), "--duration", "1", "--no-rrd",
                           "--csv", "-"], capture_output=True, text=True, env=_environment(), cwd=tmp_path)  # fmt: skip
    assert done.returncode == 0, done.stderr
    table = np.genfromtxt(io.StringIO(done.stdout), delimiter=",", names=True)
    assert table["t"][-1] == pytest.approx(1.0) and len(table) == 101
    assert "Reached the end time" in done.stderr and "wrote standard output" in done.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("second", ["--csv", "--parquet"])
def test_two_outputs_on_one_file_are_refused_before_the_run(tmp_path, second):
    (tmp_path / "sub").mkdir()
    result = _simulate("--out", tmp_path / "run.out", second, tmp_path / "sub" / ".." / "run.out")
    assert result.exit_code == 2
    assert "name the same file; the second would overwrite the first" in result.output
    assert "Reached the end time" not in result.output and list(tmp_path.iterdir()) == [tmp_path / "sub"]


def test_csv_onto_a_link_to_standard_output_is_refused_and_the_link_kept(tmp_path):
    link = tmp_path / "out.csv"
    link.symlink_to("/proc/self/fd/1")  # before: replaced by a regular file
    result = _simulate("--no-rrd", "--csv", link)
    assert result.exit_code == 2
    assert "is a symbolic link (to `/proc/self/fd/1`)" in result.output
    assert os.readlink(link) == "/proc/self/fd/1"


def test_outputs_onto_a_device_write_through_it(tmp_path):
    device = tmp_path / "null"
    if os.geteuid() == 0:
        os.mknod(device, stat.S_IFCHR | 0o666, os.makedev(1, 3))  # a private /dev/null: never the machine's
    else:
        device = "/dev/null"
    result = _simulate("--duration", "1", "--out", device)
    assert result.exit_code == 0, result.output
    assert stat.S_ISCHR(os.lstat(device).st_mode)


def test_a_directory_as_output_is_refused_before_the_run(tmp_path):
    result = _simulate("--no-rrd", "--parquet", tmp_path)
    assert result.exit_code == 2
    assert "it is a directory; give a file name inside it" in result.output


def test_sigterm_while_writing_leaves_no_temporary_file(tmp_path):
    # 10^6 rows of CSV take seconds to format: time enough to catch the temporary file.
    target = tmp_path / "long.csv"
    command = [sys.executable, "-m", "mechc", "simulate", str(PENDULUM), "--integrator", "rk4", "--dt", "1e-5",
               "--no-rrd", "-q", "--csv", str(target)]  # fmt: skip
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               env=_environment())  # fmt: skip
    deadline = time.monotonic() + 600
    while not _leftovers(tmp_path) and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert _leftovers(tmp_path), "the temporary file never appeared"
    process.send_signal(signal.SIGTERM)
    output, _ = process.communicate(timeout=60)
    assert process.returncode == 128 + signal.SIGTERM, output
    assert "Traceback" not in output
    assert _leftovers(tmp_path) == [] and not target.exists()

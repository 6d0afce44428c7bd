"""Model files are read safely (mechc/source/model_file.py): links, non-regular files, size.

The policy (README "Errors"): a symbolic link is followed only while its real target
stays inside the model root (the current directory when the file lies under it, else
the file's own directory); only regular files are read, never blocking; the size is
checked before reading and at most the limit + 1 bytes are read.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from mechc.cli import app
from mechc.errors import ModelError
from mechc.source import load_source
from mechc.source import model_file
from mechc.source.model_file import MAX_BYTES

ROOT = Path(__file__).resolve().parent.parent
SECRET = "mechc_test_secret_value_7f3a"
MODEL = (ROOT / "models" / "pendulum.yaml").read_text(encoding="utf-8")
posix_only = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs POSIX FIFOs and /proc")


def _refusal(path) -> str:
    with pytest.raises(ModelError) as raised:
        load_source(path)
    return raised.value.format()


@pytest.fixture
def checkout(tmp_path, monkeypatch):
    """A repository checkout as the current directory, with a models/ folder."""
    (tmp_path / "models").mkdir()
    monkeypatch.chdir(tmp_path)
    return tmp_path


@posix_only
def test_a_link_to_the_environment_is_refused_and_no_secret_is_printed(checkout, monkeypatch):
    monkeypatch.setenv("MECHC_SECRET_FOR_TEST", SECRET)
    (checkout / "models" / "environ.yaml").symlink_to("/proc/self/environ")
    message = _refusal("models/environ.yaml")
    assert "cannot read models/environ.yaml: it resolves through a symbolic link to `/proc/" in message
    assert SECRET not in message
    for command in (["validate"], ["check"], ["simulate", "--no-rrd"], ["equations"], ["inspect"]):
        result = CliRunner().invoke(app, [*command, "models/environ.yaml"])
        assert result.exit_code == 2, (command, result.output)
        assert SECRET not in result.output and "Traceback" not in result.output
        assert "symbolic link" in result.output


@posix_only
def test_a_proc_file_inside_the_root_is_refused_by_its_size(monkeypatch):
    # From `/`, /proc lies inside the root; /proc files are "regular" with st_size 0.
    monkeypatch.setenv("MECHC_SECRET_FOR_TEST", SECRET)
    monkeypatch.chdir("/")
    message = _refusal("proc/self/environ")
    assert "its size is 0 bytes but" in message and "not an ordinary file" in message
    assert SECRET not in message


def test_a_link_to_a_regular_file_inside_the_root_is_followed(checkout):
    (checkout / "shared").mkdir()
    (checkout / "shared" / "pendulum.yaml").write_text(MODEL, encoding="utf-8")
    (checkout / "models" / "pendulum.yaml").symlink_to("../shared/pendulum.yaml")
    assert load_source("models/pendulum.yaml").data["name"] == "pendulum"
    result = CliRunner().invoke(app, ["validate", "models/pendulum.yaml"])
    assert result.exit_code == 0, result.output


def test_a_link_to_a_regular_file_outside_the_root_is_refused(checkout, tmp_path_factory):
    outside = tmp_path_factory.mktemp("elsewhere") / "secret.yaml"
    outside.write_text(f"token: {SECRET}\n", encoding="utf-8")
    (checkout / "models" / "model.yaml").symlink_to(outside)
    message = _refusal("models/model.yaml")
    assert f"outside `{checkout}`" in message and SECRET not in message


def test_a_linked_directory_cannot_lead_out_of_the_checkout(checkout, tmp_path_factory):
    outside = tmp_path_factory.mktemp("elsewhere")
    (outside / "model.yaml").write_text(MODEL, encoding="utf-8")
    (checkout / "linked").symlink_to(outside, target_is_directory=True)
    assert "symbolic link" in _refusal("linked/model.yaml")


def test_outside_the_current_directory_the_root_is_the_files_own_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)  # the files below are not under the current directory
    (tmp_path / "variants").mkdir()
    (tmp_path / "variants" / "pendulum.yaml").write_text(MODEL, encoding="utf-8")
    (tmp_path / "inside.yaml").symlink_to("variants/pendulum.yaml")
    assert load_source(tmp_path / "inside.yaml").data["name"] == "pendulum"
    (tmp_path / "beside.yaml").write_text(MODEL, encoding="utf-8")
    (tmp_path / "variants" / "up.yaml").symlink_to("../beside.yaml")
    assert f"outside `{tmp_path / 'variants'}`" in _refusal(tmp_path / "variants" / "up.yaml")


@posix_only
def test_a_fifo_is_refused_without_blocking(checkout):
    os.mkfifo(checkout / "models" / "fifo.yaml")
    (checkout / "models" / "to_fifo.yaml").symlink_to("fifo.yaml")
    for name in ("fifo.yaml", "to_fifo.yaml"):
        # In a child process: a reader that blocked on the FIFO would never return.
        result = subprocess.run(
            [sys.executable, "-m", "mechc", "validate", f"models/{name}"],
            capture_output=True, text=True, timeout=120, cwd=checkout,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
        )  # fmt: skip
        assert result.returncode == 2, result.stderr
        assert f"cannot read models/{name}: it is a named pipe (FIFO), not a regular file" in result.stderr


@posix_only
def test_devices_and_directories_are_refused_before_opening(checkout, monkeypatch):
    opened = []
    monkeypatch.setattr(model_file.os, "open", lambda path, *a, **k: opened.append(path))
    assert "it is a character device, not a regular file" in _refusal("/dev/zero")
    monkeypatch.chdir("/")
    assert "it is a character device, not a regular file" in _refusal("dev/zero")
    assert "it is a directory, not a regular file" in _refusal(checkout / "models")
    assert opened == []  # refused from stat, nothing was opened


def test_a_link_to_dev_zero_is_refused(checkout):
    (checkout / "models" / "zero.yaml").symlink_to("/dev/zero")
    assert "symbolic link to `/dev/zero`" in _refusal("models/zero.yaml")


def test_the_size_limit_is_checked_before_reading(checkout, monkeypatch):
    big = checkout / "models" / "big.yaml"
    with big.open("wb") as handle:
        handle.truncate(MAX_BYTES + 10)  # sparse: no disk used
    monkeypatch.setattr(model_file, "_read_at_most", lambda *a: pytest.fail("read a file over the limit"))
    assert f"it is larger than the limit of {MAX_BYTES} bytes ({MAX_BYTES + 10} bytes)" in _refusal(big)


@posix_only
def test_no_more_than_the_limit_plus_one_byte_is_read(monkeypatch):
    # A /proc file reports st_size 0, so only the read itself can stop at the limit.
    monkeypatch.setenv("MECHC_SECRET_FOR_TEST", SECRET)
    monkeypatch.chdir("/")
    monkeypatch.setattr(model_file, "MAX_BYTES", 50)
    returned = []
    real_read = os.read
    monkeypatch.setattr(model_file.os, "read", lambda fd, n: returned.append(real_read(fd, n)) or returned[-1])
    message = _refusal("proc/self/environ")
    assert sum(len(chunk) for chunk in returned) == 51
    assert "it is larger than the limit of 50 bytes" in message and SECRET not in message

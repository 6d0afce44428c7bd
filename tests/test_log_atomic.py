"""Atomic output: the target is either the old file or the complete new one, never a part."""

from __future__ import annotations

import os
import stat
import threading
import time
from pathlib import Path

import pytest

from mechc.errors import MechcError, OutputError
from mechc.log import atomic_output, atomic_path
from mechc.log.atomic import same_output_files


def _leftovers(directory):
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_success_replaces_target_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "out.bin"
    target.write_bytes(b"old")
    with atomic_output(target) as file:
        file.write(b"new contents")
    assert target.read_bytes() == b"new contents"
    assert _leftovers(tmp_path) == []


def test_text_mode(tmp_path):
    target = tmp_path / "out.txt"
    with atomic_output(target, "w", encoding="utf-8") as file:
        file.write("θ = 1\n")
    assert target.read_text(encoding="utf-8") == "θ = 1\n"


def test_temporary_file_is_beside_the_target_until_the_end(tmp_path):
    target = tmp_path / "run.csv"
    with atomic_output(target) as file:
        temporary = file.name
        assert os.path.dirname(temporary) == str(tmp_path)
        assert os.path.basename(temporary).startswith(".run.csv.")
        assert not target.exists()
    assert not os.path.exists(temporary)


def test_exception_keeps_existing_target_byte_identical(tmp_path):
    target = tmp_path / "out.bin"
    original = bytes(range(256)) * 10
    target.write_bytes(original)
    with pytest.raises(RuntimeError, match="boom"):
        with atomic_output(target) as file:
            file.write(b"partial")
            raise RuntimeError("boom")
    assert target.read_bytes() == original
    assert _leftovers(tmp_path) == []


def _killed_writer(file, rows):
    """Writes half the rows, then dies as a killed process would (from the writer's view)."""
    for k in range(rows // 2):
        file.write(f"{k}\n".encode())
    raise KeyboardInterrupt


def test_writer_killed_mid_write_leaves_no_partial_target(tmp_path):
    target = tmp_path / "new.csv"
    with pytest.raises(KeyboardInterrupt):
        with atomic_output(target) as file:
            _killed_writer(file, 1000)
    assert not target.exists()
    assert _leftovers(tmp_path) == []


def test_atomic_path_library_writes_the_path(tmp_path):
    target = tmp_path / "lib.out"
    target.write_bytes(b"old")
    with atomic_path(target) as temporary:
        assert temporary.parent == tmp_path and temporary != target
        temporary.write_bytes(b"written by a library")
        assert target.read_bytes() == b"old"
    assert target.read_bytes() == b"written by a library"
    assert _leftovers(tmp_path) == []


def test_atomic_path_failure_removes_temporary_and_keeps_target(tmp_path):
    target = tmp_path / "lib.out"
    target.write_bytes(b"old")
    with pytest.raises(ValueError):
        with atomic_path(target) as temporary:
            temporary.write_bytes(b"half")
            raise ValueError("library failed")
    assert target.read_bytes() == b"old"
    assert _leftovers(tmp_path) == []


def test_new_file_gets_default_permissions_not_mkstemp_0600(tmp_path):
    target = tmp_path / "perm.bin"
    with atomic_output(target) as file:
        file.write(b"x")
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_missing_directory_is_an_output_error_naming_the_path(tmp_path):
    target = tmp_path / "no" / "such" / "dir" / "out.rrd"
    with pytest.raises(OutputError) as caught:
        with atomic_output(target) as file:
            file.write(b"never")
    assert str(target) in str(caught.value)
    assert isinstance(caught.value, MechcError) and isinstance(caught.value, OSError)
    with pytest.raises(OutputError, match="does not exist|not an existing directory"):
        with atomic_path(target):
            pass


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root ignores directory permissions")
def test_unwritable_directory_is_an_output_error(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        with pytest.raises(OutputError, match="locked"):
            with atomic_output(locked / "out.bin") as file:
                file.write(b"never")
    finally:
        locked.chmod(0o700)


def test_only_whole_file_modes():
    with pytest.raises(ValueError, match="mode must be"):
        with atomic_output("x", "ab"):
            pass


def test_os_error_on_rename_is_an_output_error_and_cleans_up(tmp_path):
    target = tmp_path / "is_a_directory"
    target.mkdir()
    with pytest.raises(OutputError, match="is_a_directory"):
        with atomic_output(target) as file:
            file.write(b"data")
    assert target.is_dir()
    assert _leftovers(tmp_path) == []


# --- Targets that are not regular files: written through or refused, never replaced ---------------


@pytest.fixture
def null_device(tmp_path):
    """A character device that discards writes: a private copy of /dev/null when root (so that no
    test can ever replace the machine's /dev/null), else /dev/null itself (which a user cannot replace)."""
    if os.geteuid() == 0:
        node = tmp_path / "null"
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
        return node
    return Path("/dev/null")


def test_a_character_device_is_written_through_not_replaced(null_device):
    with atomic_output(null_device, "w") as file:
        file.write("t,x\n0,1\n")
    with atomic_path(null_device) as path:
        assert path == null_device  # a library writes the device itself
        path.write_bytes(b"library output")
    assert stat.S_ISCHR(os.lstat(null_device).st_mode)
    assert _leftovers(null_device.parent) == []


def test_a_fifo_is_written_through_to_its_reader(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()), daemon=True)
    reader.start()
    deadline = time.monotonic() + 30
    while True:  # the reader's open() must come first; then the writer finds it
        try:
            with atomic_output(fifo) as file:
                file.write(b"rows\n" * 1000)
            break
        except OutputError:
            assert time.monotonic() < deadline, "the reader never opened the FIFO"
            time.sleep(0.01)
    reader.join(30)
    assert received == [b"rows\n" * 1000]
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_fifo_nobody_reads_is_refused_without_waiting(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(OutputError, match="a FIFO that no process reads; start the reader first"):
        with atomic_output(fifo) as file:
            file.write(b"never")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


@pytest.mark.parametrize("points_to", ["file", "/proc/self/fd/1", "missing"])
def test_a_symbolic_link_is_refused_and_left_as_it_was(tmp_path, points_to):
    target = tmp_path / "precious.txt"
    target.write_text("keep me")
    destination = {"file": str(target), "missing": str(tmp_path / "nothing")}.get(points_to, points_to)
    link = tmp_path / "out.csv"
    link.symlink_to(destination)
    with pytest.raises(OutputError, match=r"is a symbolic link .*Give the link's target as the path"):
        with atomic_output(link) as file:
            file.write(b"data")
    assert os.readlink(link) == destination and target.read_text() == "keep me"
    assert _leftovers(tmp_path) == []


def test_a_directory_is_refused_with_a_file_name_to_use(tmp_path):
    with pytest.raises(OutputError, match=r"it is a directory; give a file name inside it, e\.g\."):
        with atomic_path(tmp_path):
            pass


def test_standard_output_is_refused_for_a_path_written_by_a_library():
    with pytest.raises(OutputError, match=r"only CSV goes there \(--csv -\)"):
        with atomic_path("-"):
            pass


def test_a_long_legal_name_is_written(tmp_path):
    target = tmp_path / ("r" * 246 + ".csv")  # 250 bytes: the temporary name must not add to it
    with atomic_output(target) as file:
        file.write(b"data")
    assert target.read_bytes() == b"data"
    assert _leftovers(tmp_path) == []


def test_outputs_that_name_one_file_are_found(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "linked").symlink_to(tmp_path / "sub")
    existing = tmp_path / "sub" / "a.csv"
    existing.write_text("")
    os.link(existing, tmp_path / "hard.csv")
    assert same_output_files([tmp_path / "sub" / "a.csv", tmp_path / "sub" / ".." / "sub" / "a.csv"]) is not None
    assert same_output_files([tmp_path / "linked" / "new.csv", tmp_path / "sub" / "new.csv"]) is not None
    assert same_output_files([existing, tmp_path / "hard.csv"]) is not None
    assert same_output_files([tmp_path / "a.rrd", tmp_path / "a.csv", "-"]) is None

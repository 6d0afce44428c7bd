"""Atomic output: the target is either the old file or the complete new one, never a part."""

from __future__ import annotations

import os

import pytest

from mechc.errors import MechcError, OutputError
from mechc.log import atomic_output, atomic_path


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

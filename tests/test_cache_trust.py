"""Integrity and trust of the cache: nothing another user could have written is run, nothing broken is reused.

Each scenario starts fresh Python processes on a private cache, as a user's next
``mechc simulate`` would. "Another user" is played with ``os.chown`` to an unused uid
(the tests run as root, who may do that); "writable by others" with ``chmod o+w``.
A planted module or pickle would create a marker file when run.
"""

from __future__ import annotations

import json
import os
import pickle
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from mechc.codegen.module_loader import SEAL_PREFIX, sealed

from .conftest import MODELS, ROOT

OTHER_UID = 54321
MODEL = MODELS / "pendulum.yaml"
needs_root = pytest.mark.skipif(os.geteuid() != 0, reason="chown to another user needs root")

PROBE = r"""
import json, sys
from mechc.pipeline import compile_model, load_model
from mechc.codegen import load_cached
model = load_model(sys.argv[1])
warm = load_cached(model) is not None
compiled = compile_model(model)
run = compiled.simulate(integrator=sys.argv[2], duration=0.5, dt=0.1)
from mechc.simulate.driver_module import entry_point
entry = entry_point(sys.argv[2] + "_driver_c")  # from mechc's object cache, or compiled through numba here
numba_used = "numba" in sys.modules
driver_hits = driver_misses = 0
if numba_used:  # the driver's steps and helpers: numba functions of the driver module, cache=True
    from numba.core.registry import CPUDispatcher
    from mechc.simulate.driver_module import driver_module
    module = driver_module()
    functions = [f for f in vars(module).values() if isinstance(f, CPUDispatcher) and f.py_func.__module__ == module.__name__]
    driver_hits = sum(sum(f.stats.cache_hits.values()) for f in functions)
    driver_misses = sum(sum(f.stats.cache_misses.values()) for f in functions)
print(json.dumps({
    "warm": warm,
    "module": compiled.module.__file__,
    "rows": len(run.times),
    "outcome": run.outcome.name,
    "theta_end": float(run.column("theta")[-1]),
    "cache_hits": compiled.kernels.machine("rhs").cache_hits,  # the model's machine code from the cache
    "driver_from_cache": int(entry.from_cache),  # the driver's entry point from mechc's object cache
    "driver_cache_hits": driver_hits,  # numba's cache hits of the driver's helpers, when its entry was compiled here
    "driver_cache_misses": driver_misses,  # ... and what numba compiled of them instead
    "numba": numba_used,
}))
"""


def _probe(cache_dir, *, integrator="rk4", env=None):
    environment = {**os.environ, "MECHC_CACHE_DIR": str(cache_dir), "PYTHONPATH": str(ROOT), **(env or {})}
    done = subprocess.run([sys.executable, "-c", PROBE, str(MODEL), integrator], env=environment,
                          capture_output=True, text=True, timeout=600)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1]), done.stderr


def _module_file(cache_dir) -> Path:
    (path,) = Path(cache_dir).glob("mechc_pendulum_*.py")
    return path


def _payload(marker: Path) -> str:
    return f"\nopen({str(marker)!r}, 'w').close()\n"


@pytest.fixture(scope="module")
def warm_cache(tmp_path_factory):
    """A cache a first run filled (module and numba's machine code for rk4): copied by each test."""
    cache = tmp_path_factory.mktemp("warm") / "cache"
    first, _ = _probe(cache)
    assert not first["warm"] and first["rows"] == 6
    return cache, first


def _copy_of(warm_cache, tmp_path) -> Path:
    import shutil

    cache = tmp_path / "cache"
    shutil.copytree(warm_cache[0], cache, symlinks=True)
    os.chmod(cache, 0o700)
    return cache


# --- the directory --------------------------------------------------------------------------------


def test_a_new_cache_directory_is_private(tmp_path):
    cache = tmp_path / "a" / "b" / "cache"
    _probe(cache)
    assert stat.S_IMODE(os.stat(cache).st_mode) == 0o700
    assert stat.S_IMODE(os.stat(cache / "__pycache__").st_mode) == 0o700
    assert stat.S_IMODE(os.stat(_module_file(cache)).st_mode) == 0o600


@pytest.mark.parametrize("mode, who", [(0o777, "other users"), (0o770, "its group")])
def test_a_cache_directory_others_can_write_is_not_used(warm_cache, tmp_path, mode, who):
    cache = _copy_of(warm_cache, tmp_path)
    marker = tmp_path / "planted_ran"
    module = _module_file(cache)
    module.write_text(sealed(module.read_text().partition("\n")[2] + _payload(marker)))
    os.chmod(module, 0o600)  # looks like ours, but anyone could have put it there
    os.chmod(cache, mode)
    result, stderr = _probe(cache)
    assert not marker.exists()
    assert f"does not use the cache directory {cache}: it is writable by {who}" in stderr and "chmod 700" in stderr
    assert not result["warm"] and result["rows"] == 6
    assert stat.S_IMODE(os.stat(cache).st_mode) == mode, "left as it is"


def test_a_readable_cache_directory_of_ours_is_used(warm_cache, tmp_path):
    cache = _copy_of(warm_cache, tmp_path)
    os.chmod(cache, 0o755)
    result, stderr = _probe(cache)
    assert result["warm"] and result["cache_hits"] == 1 and "warning" not in stderr


@needs_root
def test_a_cache_directory_of_another_user_is_not_used(warm_cache, tmp_path):
    cache = _copy_of(warm_cache, tmp_path)
    marker = tmp_path / "planted_ran"
    module = _module_file(cache)
    module.write_text(sealed(module.read_text().partition("\n")[2] + _payload(marker)))
    os.chown(cache, OTHER_UID, OTHER_UID)
    result, stderr = _probe(cache)
    assert not marker.exists()
    assert "does not use the cache directory" in stderr and "owned by another user" in stderr
    assert not result["warm"] and result["rows"] == 6
    assert not result["module"].startswith(str(cache))
    assert not Path(result["module"]).exists(), "the private temporary cache is removed at exit"


def test_a_cache_directory_below_a_directory_others_can_write_is_not_used(tmp_path):
    shared = tmp_path / "shared"
    shared.mkdir()
    os.chmod(shared, 0o777)  # not sticky: anyone may rename the cache away and put another in its place
    result, stderr = _probe(shared / "cache")
    assert "does not use the cache directory" in stderr and "writable by other users" in stderr
    assert not list((shared / "cache").glob("*.py"))
    assert result["rows"] == 6


@pytest.mark.parametrize("kind, why", [
    ("a file", "it exists and is not a directory"),
    ("below a file", "a part of its path is not a directory"),
    ("not creatable", "it cannot be created"),
])  # fmt: skip
def test_an_unusable_cache_directory_gives_one_warning_and_the_run_works(tmp_path, kind, why):
    blocker = tmp_path / "not_a_directory"
    blocker.write_text("x")
    cache = {"a file": blocker, "below a file": blocker / "cache", "not creatable": Path("/proc/mechc/cache")}[kind]
    result, stderr = _probe(cache)
    assert stderr.count("warning: mechc does not use the cache directory") == 1
    assert f"does not use the cache directory {cache}: {why}" in stderr
    assert result["rows"] == 6 and result["outcome"] == "finished"


def test_the_cli_reports_an_unusable_cache_directory_without_a_traceback(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    environment = {**os.environ, "MECHC_CACHE_DIR": str(blocker), "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-m", "mechc", "simulate", str(MODEL), "--duration", "0.2", "--integrator", "rk4",
         "--no-rrd", "--csv", str(tmp_path / "out.csv"), "--quiet"],
        env=environment, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert f"does not use the cache directory {blocker}: it exists and is not a directory" in done.stderr
    assert (tmp_path / "out.csv").exists()


def test_an_untrusted_numba_cache_directory_is_refused_with_a_clear_message(tmp_path):
    numba_dir = tmp_path / "numba_shared"
    numba_dir.mkdir()
    os.chmod(numba_dir, 0o777)
    environment = {**os.environ, "MECHC_CACHE_DIR": str(tmp_path / "cache"), "NUMBA_CACHE_DIR": str(numba_dir / "x"),
                   "PYTHONPATH": str(ROOT)}  # fmt: skip
    done = subprocess.run(
        [sys.executable, "-m", "mechc", "simulate", str(MODEL), "--duration", "0.2", "--no-rrd", "--quiet"],
        env=environment, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert "numba's cache directory" in done.stderr and "NUMBA_CACHE_DIR" in done.stderr


# --- the module file ------------------------------------------------------------------------------


@needs_root
@pytest.mark.parametrize("how", ["owned by another user", "writable by other users"])
def test_a_planted_module_is_never_imported(warm_cache, tmp_path, how):
    cache = _copy_of(warm_cache, tmp_path)
    marker = tmp_path / "planted_ran"
    module = _module_file(cache)
    planted = module.read_text().partition("\n")[2] + _payload(marker)
    module.write_text(sealed(planted))  # a correct seal: anyone can compute a SHA-256
    if how == "owned by another user":
        os.chown(module, OTHER_UID, OTHER_UID)
    else:
        os.chmod(module, 0o646)
    result, stderr = _probe(cache)
    assert not marker.exists(), "the planted module ran"
    assert f"rebuilding the cached module {module}: it is {how}" in stderr
    assert not result["warm"] and result["rows"] == 6
    assert result["theta_end"] == warm_cache[1]["theta_end"]
    info = os.stat(module)
    assert info.st_uid == os.geteuid() and stat.S_IMODE(info.st_mode) == 0o600
    assert str(marker) not in module.read_text()


def test_the_planted_module_of_the_tests_would_run_if_trusted(warm_cache, tmp_path):
    """Control for the test above: the same file, ours and private, is imported (and runs its payload)."""
    cache = _copy_of(warm_cache, tmp_path)
    marker = tmp_path / "planted_ran"
    module = _module_file(cache)
    module.write_text(sealed(module.read_text().partition("\n")[2] + _payload(marker)))
    os.chmod(module, 0o600)
    result, _ = _probe(cache)
    assert marker.exists() and result["warm"]


@pytest.mark.parametrize(
    "damage",
    ["truncated in the loops", "truncated in the kernels", "garbage", "edited", "no seal", "empty"],
)
def test_a_damaged_module_is_detected_and_rebuilt(warm_cache, tmp_path, damage):
    cache = _copy_of(warm_cache, tmp_path)
    module = _module_file(cache)
    text = module.read_text()
    if damage == "truncated in the loops":  # used to "reach the end time" with 0 rows (now: in a kernel body)
        cut = text.index("def observe")
        damaged = text[: text.index("\n", text.index("out[", cut)) + 1]
    elif damage == "truncated in the kernels":  # used to be a SyntaxError on every later run
        damaged = text[: text.index("def rhs") + 20]
    elif damage == "garbage":
        damaged = "\udcff\x00 not python {{{"
    elif damage == "edited":  # the seal line kept, a coefficient changed
        damaged = text.replace("math.sin", "2.0*math.sin", 1)
        assert damaged != text
    elif damage == "no seal":  # e.g. written by an older mechc under the same name
        damaged = text.partition("\n")[2]
    else:
        damaged = ""
    module.write_bytes(damaged.encode("utf-8", "surrogateescape"))
    result, stderr = _probe(cache)
    assert f"rebuilding the cached module {module}" in stderr
    assert not result["warm"]
    assert result["rows"] == 6 and result["outcome"] == "finished"
    assert result["theta_end"] == warm_cache[1]["theta_end"]
    assert module.read_text() == text
    again, stderr = _probe(cache)
    assert again["warm"] and "rebuilding" not in stderr


def test_a_module_file_replaced_by_a_fifo_does_not_hang(warm_cache, tmp_path):
    cache = _copy_of(warm_cache, tmp_path)
    module = _module_file(cache)
    module.unlink()
    os.mkfifo(module)
    result, stderr = _probe(cache)
    assert "it is not a regular file" in stderr and result["rows"] == 6
    assert stat.S_ISREG(os.lstat(module).st_mode)


def test_the_seal_is_the_sha256_of_the_text(warm_cache):
    import hashlib

    first, _, rest = _module_file(warm_cache[0]).read_text().partition("\n")
    assert first == SEAL_PREFIX + hashlib.sha256(rest.encode()).hexdigest()


# --- numba's index and data files -----------------------------------------------------------------


class _Planted:
    """Unpickling this runs ``open(marker, "w")``: what a planted numba index could do."""

    def __init__(self, marker: str):
        self.marker = marker

    def __reduce__(self):
        return (open, (self.marker, "w"))


def _through_numba(cache):
    """Remove mechc's object code of the drivers' entry points, so that the next run goes through numba
    (which then reads its own cache files of the drivers); returns ``cache``."""
    for entry in cache.glob("mechc_drivers_*.native"):
        entry.unlink()
    return cache


def _numba_files(cache, suffix):
    """numba's files of the rk4 driver: of its step and helpers, which the entry calls (the model's
    straight-line kernels are not numba's: object_cache.py; the entry is mechc's: native_driver.py)."""
    files = sorted((cache / "__pycache__").glob(f"mechc_drivers_*-*{suffix}"))
    assert any(".rk4_step-" in file.name for file in files), f"no {suffix} file of the rk4 step"
    return files


@needs_root
@pytest.mark.parametrize("suffix", [".nbi", ".nbc"])
@pytest.mark.parametrize("how", ["owned by another user", "writable by other users", "writable by its group"])
def test_a_planted_numba_file_is_never_loaded(warm_cache, tmp_path, suffix, how):
    cache = _through_numba(_copy_of(warm_cache, tmp_path))
    marker = tmp_path / "pickle_ran"
    for planted in _numba_files(cache, suffix):
        planted.write_bytes(pickle.dumps(_Planted(str(marker))))
        if how == "owned by another user":
            os.chown(planted, OTHER_UID, OTHER_UID)
        elif how == "writable by other users":
            os.chmod(planted, 0o646)
        else:
            os.chmod(cache / "__pycache__", 0o750)  # the group may enter ...
            os.chmod(planted, 0o664)  # ... and write the file
    result, stderr = _probe(cache)
    assert not marker.exists(), "numba unpickled a planted file"
    assert "removed numba's cached file" in stderr and how in stderr
    assert result["rows"] == 6 and result["theta_end"] == warm_cache[1]["theta_end"]
    assert result["driver_cache_hits"] == 0 and result["driver_cache_misses"] > 0, "recompiled"
    again, _ = _probe(_through_numba(cache))
    assert again["driver_cache_hits"] > 0 and again["driver_cache_misses"] == 0


def test_the_planted_pickle_of_the_tests_would_run_if_trusted(warm_cache, tmp_path):
    """Control for the test above: numba does unpickle a private index of ours."""
    cache = _through_numba(_copy_of(warm_cache, tmp_path))
    marker = tmp_path / "pickle_ran"
    for planted in _numba_files(cache, ".nbi"):
        planted.write_bytes(pickle.dumps(_Planted(str(marker))))
        os.chmod(planted, 0o600)
    _probe(cache)
    assert marker.exists()


def test_group_writable_numba_files_in_a_private_directory_are_kept(warm_cache, tmp_path):
    """Under umask 002 numba writes 0664 files; in a 0700 directory no group member can reach them."""
    cache = _through_numba(_copy_of(warm_cache, tmp_path))
    for index in _numba_files(cache, ".nbi"):
        os.chmod(index, 0o664)
    result, stderr = _probe(cache)
    assert result["driver_cache_hits"] > 0 and result["driver_cache_misses"] == 0 and "removed" not in stderr


def test_a_planted_pycache_link_is_replaced_by_a_private_directory(warm_cache, tmp_path):
    cache = _through_numba(_copy_of(warm_cache, tmp_path))
    elsewhere = tmp_path / "elsewhere"
    (cache / "__pycache__").rename(elsewhere)
    (cache / "__pycache__").symlink_to(elsewhere)
    result, _ = _probe(cache)
    pycache = cache / "__pycache__"
    assert not pycache.is_symlink() and stat.S_IMODE(os.stat(pycache).st_mode) == 0o700
    assert result["driver_cache_hits"] == 0 and result["rows"] == 6


@needs_root
def test_numba_files_under_numba_cache_dir_are_checked_too(tmp_path):
    """With $NUMBA_CACHE_DIR numba keeps the pickles there, away from the module: they are found and checked."""
    numba_dir = tmp_path / "numba"
    numba_dir.mkdir(mode=0o700)
    settings = {"env": {"NUMBA_CACHE_DIR": str(numba_dir)}}
    cache = tmp_path / "cache"
    _probe(cache, **settings)
    assert not list((cache / "__pycache__").glob("*.nbi"))
    indexes = sorted(numba_dir.rglob("mechc_drivers_*-*.nbi"))
    assert any(".rk4_step-" in index.name for index in indexes)
    warm, _ = _probe(_through_numba(cache), **settings)
    assert warm["driver_cache_hits"] > 0 and warm["driver_cache_misses"] == 0
    marker = tmp_path / "pickle_ran"
    for planted in indexes:
        planted.write_bytes(pickle.dumps(_Planted(str(marker))))
        os.chown(planted, OTHER_UID, OTHER_UID)
    result, stderr = _probe(_through_numba(cache), **settings)
    assert not marker.exists() and "removed numba's cached file" in stderr
    assert result["driver_cache_hits"] == 0 and result["rows"] == 6


# --- mechc's object code of the drivers' entry points ---------------------------------------------


def _driver_entry(cache) -> Path:
    (entry,) = cache.glob("mechc_drivers_*.rk4_driver_c.native")
    return entry


def test_a_warm_run_loads_the_driver_from_its_object_code_without_numba(warm_cache, tmp_path):
    cache = _copy_of(warm_cache, tmp_path)
    entry = _driver_entry(cache)
    assert stat.S_IMODE(os.stat(entry).st_mode) == 0o600 and entry.read_bytes().startswith(b"MECHC-NATIVE 2 ")
    result, stderr = _probe(cache)
    assert result["warm"] and result["driver_from_cache"] == 1 and result["cache_hits"] == 1
    assert not result["numba"] and "warning" not in stderr
    assert result["theta_end"] == warm_cache[1]["theta_end"]


def _truncated(data: bytes) -> bytes:
    return data[: len(data) // 2]


def _edited(data: bytes) -> bytes:
    return data[:-10] + bytes(b ^ 0xFF for b in data[-10:])


def _foreign(data: bytes) -> bytes:
    header, _, payload = data.partition(b"\n")
    parts = header.split(b" ")
    parts[2] = b"0" * len(parts[2])  # the key of another driver text, mechc, numba or machine
    return b" ".join(parts) + b"\n" + payload


@pytest.mark.parametrize("damage, problem", [
    (_truncated, "its content does not match its checksum (truncated or edited)"),
    (_edited, "its content does not match its checksum (truncated or edited)"),
    (_foreign, "it was compiled from another driver, mechc, numba or machine"),
    (lambda data: b"#!/bin/sh\n" + data, "it is not mechc machine code (no header)"),
])  # fmt: skip
def test_a_damaged_driver_object_is_removed_and_compiled_again(warm_cache, tmp_path, damage, problem):
    cache = _copy_of(warm_cache, tmp_path)
    entry = _driver_entry(cache)
    whole = entry.read_bytes()
    entry.write_bytes(damage(whole))
    result, stderr = _probe(cache)
    assert f"compiling the driver again: its cached machine code {entry} cannot be used: {problem}" in stderr
    assert result["driver_from_cache"] == 0 and result["numba"] and result["rows"] == 6
    assert result["theta_end"] == warm_cache[1]["theta_end"]
    assert entry.read_bytes().startswith(b"MECHC-NATIVE 2 ") and len(entry.read_bytes()) > len(whole) // 2
    again, _ = _probe(cache)
    assert again["driver_from_cache"] == 1 and not again["numba"]


def test_a_driver_object_others_can_write_is_not_loaded(warm_cache, tmp_path):
    cache = _copy_of(warm_cache, tmp_path)
    entry = _driver_entry(cache)
    os.chmod(entry, 0o646)
    result, stderr = _probe(cache)
    assert f"its cached machine code {entry} cannot be used: it is writable by other users" in stderr
    assert result["driver_from_cache"] == 0 and result["theta_end"] == warm_cache[1]["theta_end"]

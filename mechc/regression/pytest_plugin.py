"""The pytest plugin (entry point ``pytest11``): ``pytest models/`` runs every model's checks.

A model file (``.yaml``/``.yml`` starting with ``mechc:``) given on the command line, or
lying under a directory given there, is collected as one test item per check: ``outcome``,
``finite``, ``power_balance``, each of ``checks.expect`` by its name, and ``golden`` when the
model has a reference run. Plain ``pytest`` (``testpaths`` or the current directory) collects
no model files; ``collect_ignore_glob`` in a ``conftest.py`` leaves some out (e.g. a
catalogue of invalid models). The model is run once, at its first item;
``--mechc-record`` writes the reference runs instead of comparing with them, and
``--mechc-exact`` compares at zero tolerance.
"""

from __future__ import annotations

from pathlib import Path

import pytest

_DEFAULT_ITEMS = ("outcome", "finite", "power_balance")


def pytest_addoption(parser):
    group = parser.getgroup("mechc")
    group.addoption("--mechc-record", action="store_true", help="mechc: write each model's reference run.")
    group.addoption("--mechc-exact", action="store_true", help="mechc: compare with references at zero tolerance.")


def pytest_collect_file(file_path: Path, parent):
    if file_path.suffix not in (".yaml", ".yml") or not _given(parent.config, file_path):
        return None
    from .discover import is_model_file

    if not is_model_file(file_path):
        return None
    return ModelFile.from_parent(parent, path=file_path)


def _given(config, file_path: Path) -> bool:
    """Whether ``file_path`` is, or lies under, a path named on the command line."""
    if config.args_source != pytest.Config.ArgsSource.ARGS:
        return False  # testpaths or the current directory: not asked for
    resolved = file_path.resolve()
    for arg in config.args:
        given = Path(str(arg).split("::")[0])
        given = (Path(config.invocation_params.dir) / given).resolve() if not given.is_absolute() else given.resolve()
        if resolved == given or given in resolved.parents:
            return True
    return False


class ModelFile(pytest.File):
    """A model file: its checks are the items (names read from the file, results from one run)."""

    def collect(self):
        from ..source import load_source

        try:
            data = load_source(self.path).data
        except Exception:  # an unreadable model is one failing item that shows the located error
            data = {}
        checks = data.get("checks") if isinstance(data.get("checks"), dict) else {}
        names = list(_DEFAULT_ITEMS)
        for item in checks.get("expect") or []:
            if isinstance(item, dict) and isinstance(item.get("name"), str) and item["name"] not in names:
                names.append(item["name"])
        if "golden" in checks:
            names.append("golden")
        for name in names:
            yield CheckItem.from_parent(self, name=name)

    def report(self):
        if not hasattr(self, "_report"):
            from .runner import RunOptions, check_model

            config = self.config
            options = RunOptions(record=config.getoption("mechc_record"), exact=config.getoption("mechc_exact"))
            self._report = check_model(self.path, options)
        return self._report


class CheckFailed(Exception):
    pass


class CheckItem(pytest.Item):
    def runtest(self):
        report = self.parent.report()
        if report.interrupted:
            raise KeyboardInterrupt
        results = [r for r in report.results if r.name == self.name or
                   (self.name == "golden" and r.name.startswith("golden["))]  # fmt: skip
        if report.error is not None and (not results or self.name == "golden"):
            raise CheckFailed(report.error)
        if not results:
            if self.name == "golden" and self.config.getoption("mechc_record"):
                return
            pytest.skip(f"no check `{self.name}` applies to this model")
        failed = [r for r in results if not r.passed]
        if failed:
            raise CheckFailed("\n".join(f"{r.file}:{r.line}: check `{r.name}` failed: {r.message}" for r in failed))

    def repr_failure(self, excinfo):
        if isinstance(excinfo.value, CheckFailed):
            return str(excinfo.value)
        return super().repr_failure(excinfo)

    def reportinfo(self):
        return self.path, None, f"{self.path.name}::{self.name}"

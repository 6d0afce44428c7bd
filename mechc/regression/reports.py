"""What ``mechc check`` writes for CI: JUnit XML, JSON and GitHub Actions annotations.

JUnit: one ``testsuite`` per model file, one ``testcase`` per check (``classname`` the
model, ``name`` the check, ``file`` and ``line`` of the check), a ``failure`` whose text
starts with ``file:line``; an invalid model is one ``testcase`` named ``model`` with an
``error``. JSON: ``{"format": 1, "models": [...], "summary": {...}}`` with every
result. Annotations: ``::error file=…,line=…,title=…::message`` per failing check.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from xml.etree import ElementTree as ET

from ..log.atomic import atomic_output
from .runner import ModelReport

JSON_FORMAT = 1
_LOCATION = re.compile(r"^(?P<file>[^\n:]+):(?P<line>\d+):(?P<column>\d+): ", re.MULTILINE)


def counted(number: int, noun: str) -> str:
    """``1 model``, ``2 models``: the totals lines say what they count in English."""
    return f"{number} {noun}{'' if number == 1 else 's'}"


def summary(reports: list[ModelReport]) -> dict[str, int]:
    results = [r for report in reports for r in report.results]
    return {
        "models": len(reports),
        "invalid_models": sum(report.error is not None for report in reports),
        "checks": len(results),
        "passed": sum(r.passed for r in results),
        "failed": sum(not r.passed for r in results),
    }


def write_json(reports: list[ModelReport], path: Path) -> None:
    data = {
        "format": JSON_FORMAT,
        "models": [
            {
                "path": report.path,
                "name": report.name,
                "passed": report.passed,
                "error": report.error,
                "run": report.run_message,
                "notes": report.notes,
                "seconds": report.seconds,
                "checks": [
                    {"name": r.name, "passed": r.passed, "kind": r.kind, "value": _number(r.value), "bound": r.bound,
                     "time": _number(r.time), "message": r.message, "file": r.file, "line": r.line}
                    for r in report.results
                ],
            }
            for report in reports
        ],
        "summary": summary(reports),
    }  # fmt: skip
    with atomic_output(path, "w", encoding="utf-8") as file:
        json.dump(data, file, indent=2, allow_nan=False)
        file.write("\n")


def _number(value):
    import math

    if value is None or not isinstance(value, float) or math.isfinite(value):
        return value
    return str(value)  # "nan", "inf": JSON has no such numbers


def write_junit(reports: list[ModelReport], path: Path) -> None:
    totals = summary(reports)
    root = ET.Element("testsuites", name="mechc check", tests=str(totals["checks"] + totals["invalid_models"]),
                      failures=str(totals["failed"]), errors=str(totals["invalid_models"]))  # fmt: skip
    for report in reports:
        suite = ET.SubElement(root, "testsuite", name=report.path, tests=str(len(report.results) or 1),
                              failures=str(sum(not r.passed for r in report.results)),
                              errors=str(int(report.error is not None)),
                              time=f"{report.seconds.get('total', 0.0):.3f}")  # fmt: skip
        classname = report.name or Path(report.path).stem
        if report.error is not None:
            case = ET.SubElement(suite, "testcase", classname=classname, name="model", file=report.path)
            first = _LOCATION.search(report.error)
            message = report.error.splitlines()[0] if report.error else "invalid model"
            ET.SubElement(case, "error", message=message, type="invalid model").text = report.error
            if first:
                case.set("line", first["line"])
            continue
        for result in report.results:
            case = ET.SubElement(suite, "testcase", classname=classname, name=result.name, file=result.file,
                                 line=str(result.line))  # fmt: skip
            if not result.passed:
                text = f"{result.file}:{result.line}: check `{result.name}` failed: {result.message}"
                ET.SubElement(case, "failure", message=result.message, type=result.kind).text = text
        if report.notes:
            ET.SubElement(suite, "system-out").text = "\n".join(report.notes)
    ET.indent(root)
    with atomic_output(path, "wb") as file:
        ET.ElementTree(root).write(file, encoding="utf-8", xml_declaration=True)


def github_annotations(reports: list[ModelReport]) -> list[str]:
    """``::error`` workflow commands for every failing check and invalid model (GitHub Actions syntax)."""
    lines = []
    for report in reports:
        if report.error is not None:
            for match in _LOCATION.finditer(report.error):
                end = report.error.find("\n", match.end())
                message = report.error[match.end() : end if end >= 0 else None]
                lines.append(_command("error", match["file"], match["line"], "mechc: invalid model", message,
                                      match["column"]))  # fmt: skip
            if not _LOCATION.search(report.error):
                lines.append(_command("error", report.path, "1", "mechc: invalid model", report.error))
        for result in report.results:
            if not result.passed:
                lines.append(_command("error", result.file, str(result.line), f"mechc check {result.name}",
                                      result.message))  # fmt: skip
        for note in report.notes:
            lines.append(_command("notice", report.path, "1", "mechc check", note))
    return lines


def _command(kind: str, file: str, line: str, title: str, message: str, column: str | None = None) -> str:
    where = f"file={_property(file)},line={line}" + (f",col={column}" if column else "")
    return f"::{kind} {where},title={_property(title)}::{_data(message)}"


def _data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _property(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")

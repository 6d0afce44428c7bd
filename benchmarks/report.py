"""The tables ``benchmarks/run.py`` prints: figures in, text (plain or Markdown) out.

Targets and reference figures come from the issue that asked for the benchmarks;
the references are printed beside the measurements, never measured here.
"""

from __future__ import annotations

from dataclasses import dataclass

REFERENCES = (
    "MuJoCo, RK4, 2-link chain: 4.6 µs per step (from the issue)",
    "derivation, n=12 / n=20: sympy LagrangesMethod 26 s / 160 s; PyDy Kane 3 s / 7.6 s (from the issue)",
)


@dataclass(frozen=True)
class Target:
    """One speed target: ``value(model figures) <= limit`` (or ``>=`` when ``at_least``)."""

    label: str
    short: str
    model: str
    limit: float
    unit: str
    at_least: bool = False

    @property
    def relation(self) -> str:
        return "≥" if self.at_least else "≤"

    @property
    def space(self) -> str:
        return "" if self.unit == "×" else " "

    def check(self, value: float | None) -> str:
        if value is None:
            return "n/a"
        met = value >= self.limit if self.at_least else value <= self.limit
        return "met" if met else "missed"


def _startup_s(model: dict) -> float:
    cold = model["cold"]
    return cold["load_s"] + cold["derive_s"] + cold["source_s"]


def _ratio_run(model: dict) -> float:
    return model["baseline"]["wall_s"] / model["cold"]["dopri5_wall_s"]


def _ratio_rhs(model: dict) -> float:
    return model["baseline"]["rhs_us"] * 1e3 / model["cold"]["rhs_ns"]


def _targets(figures: dict) -> list[tuple[Target, float | None]]:
    """Each applicable target with the measured value it is judged on."""
    by_name = {m["name"]: m for m in figures["models"]}
    checks = []
    if "double_pendulum" in by_name:
        step = by_name["double_pendulum"]["cold"]["rk4_step_us"]
        checks.append((Target("RK4 step, double pendulum", "RK4 step", "double_pendulum", 0.9, "µs"), step))
    cli = figures.get("cli")
    if cli:
        label = "warm `mechc simulate` with .rrd, whole process"
        checks.append((Target(label, "warm CLI", "double_pendulum", 2.0, "s"), min(cli["warm_rrd_all"])))
    for n, limit in ((12, 3.0), (20, 8.0)):
        if f"n_link_{n}" in by_name:
            checks.append((Target(f"load + derive + source, n={n}", "derive+source", f"n_link_{n}", limit, "s"),
                           _startup_s(by_name[f"n_link_{n}"])))
    for model in figures["models"]:
        label = f"baseline / mechc, 10 s run, {model['name']}"
        checks.append((Target(label, "vs baseline", model["name"], 50.0, "×", at_least=True), _ratio_run(model)))
    return checks


def _g(value: float | None) -> str:
    """Three significant digits, trailing zeros kept (2.00 is not 1.996 rounded away), no exponents."""
    if value is None:
        return "–"
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:#.3g}"


def _e(value: float | None) -> str:
    return "–" if value is None else f"{value:.1e}"


def _startup_rows(models: list[dict]) -> list[list[str]]:
    rows = []
    for m in models:
        c, w = m["cold"], m["warm"]
        warm_note = "" if w["digest_matches"] and not w["numba_cache_misses"] else " (recompiled!)"
        rows.append([
            m["name"], str(c["n_state"]), _g(c["load_s"]), _g(c["derive_s"]), _g(c["source_s"]),
            _g(c["write_import_s"]), _g(c["first_rhs_s"]), _g(c["first_rk4_s"]), _g(c["first_dopri5_s"]),
            _g(c["first_observe_s"]), _g(c["process_s"]), _g(w["compile_model_s"]), _g(w["first_rhs_s"]),
            _g(w["first_rk4_s"]), _g(w["process_s"]) + warm_note,
        ])
    return rows


def _run_rows(models: list[dict]) -> list[list[str]]:
    rows = []
    for m in models:
        c = m["cold"]
        rows.append([
            m["name"], _g(c["rhs_ns"]), _g(c["rk4_step_us"]), _g(c["observe_s"]), _g(c["rk4_wall_s"]),
            _g(c["dopri5_wall_s"]), f"{c['dopri5_steps']} ({c['dopri5_rejected']})", _e(c["rk4_drift"]),
            _e(c["dopri5_drift"]),
        ])
    return rows


def _baseline_rows(models: list[dict], checks: list[tuple[Target, float | None]]) -> list[list[str]]:
    rows = []
    for m in models:
        b = m["baseline"]
        wall = _g(b["wall_s"]) + (f" (extrapolated from {b['t_reached']:.2g} s)" if b["extrapolated"] else "")
        verdicts = [f"{t.short} {t.check(v)}" for t, v in checks if t.model == m["name"]]
        rows.append([
            m["name"], _g(b["build_s"]), _g(b["rhs_us"]), f"{_ratio_rhs(m):.0f}×", wall, _e(b["drift"]),
            f"{_ratio_run(m):.0f}×", "; ".join(verdicts),
        ])
    return rows


def _left(index: int, header: str) -> bool:
    return index == 0 or header in ("targets", "status")


def _table(title: str, header: list[str], rows: list[list[str]], markdown: bool) -> str:
    if markdown:
        lines = [f"**{title}**", "", "| " + " | ".join(header) + " |"]
        lines.append("|" + "|".join(":---" if _left(i, h) else "---:" for i, h in enumerate(header)) + "|")
        lines += ["| " + " | ".join(row) + " |" for row in rows]
        return "\n".join(lines)
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]

    def line(cells: list[str]) -> str:
        padded = [c.ljust(w) if _left(i, h) else c.rjust(w) for i, (c, w, h) in enumerate(zip(cells, widths, header))]
        return "  ".join(padded).rstrip()

    return "\n".join([title, line(header), "  ".join("-" * w for w in widths), *map(line, rows)])


def render(figures: dict, *, markdown: bool = False) -> str:
    """All tables for the figures collected by ``benchmarks/run.py``."""
    failed = [m for m in [*figures["models"], figures.get("cli") or {}] if "error" in m]
    figures = dict(figures, models=[m for m in figures["models"] if "error" not in m])
    if "error" in (figures.get("cli") or {}):
        figures["cli"] = None
    models = figures["models"]
    checks = _targets(figures)
    machine = figures["machine"]
    duration = figures["duration"]
    parts = [
        f"mechc benchmarks: python {machine['python']}, {machine['cpus']} CPUs, load average "
        f"{machine['load_average'][0]:.2f} before / {figures['load_average_after'][0]:.2f} after, "
        f"{figures['benchmark_wall_s']:.0f} s in all{' (--quick)' if figures['quick'] else ''}",
        _table(
            "Start-up, seconds. Cold: fresh process, empty cache; warm: a second process on that cache.",
            ["model", "state", "load", "derive", "source", "write+import", "JIT rhs", "JIT RK4", "JIT dopri5",
             "JIT observe", "cold process", "warm compile_model", "warm 1st rhs", "warm 1st RK4", "warm process"],
            _startup_rows(models), markdown,
        ),
        _table(
            f"Run time: {duration:g} s simulated, output every 1 ms (RK4 step 1 ms; dopri5 rtol 1e-8, atol 1e-10).",
            ["model", "ns/rhs", "µs/RK4 step", "observe s", "RK4 wall s", "dopri5 wall s",
             "dopri5 steps (rejected)", "H drift RK4", "H drift dopri5"],
            _run_rows(models), markdown,
        ),
        _table(
            "Baseline: sympy.lambdify(M, f; math, cse) + numpy.linalg.solve + solve_ivp RK45 (rtol 1e-8, atol 1e-10);"
            " ratios are baseline / mechc (the 10 s run against mechc's dopri5 at the same tolerances).",
            ["model", "lambdify build s", "µs/rhs", "× per rhs", f"solve_ivp {duration:g} s wall", "H drift",
             f"× {duration:g} s run", "targets"],
            _baseline_rows(models, checks), markdown,
        ),
    ]
    cli = figures.get("cli")
    if cli:
        parts.append(_table(
            f"`{cli['command']}`: wall time of the whole process, s (warm: least / median of "
            f"{len(cli['warm_rrd_all'])} run{'s' if len(cli['warm_rrd_all']) != 1 else ''}).",
            ["cold, --no-rrd -q", "warm, --no-rrd -q", "warm, -q --out run.rrd", ".rrd size"],
            [[_g(cli["cold_no_rrd_s"]), f"{_g(min(cli['warm_no_rrd_all']))} / {_g(cli['warm_no_rrd_s'])}",
              f"{_g(min(cli['warm_rrd_all']))} / {_g(cli['warm_rrd_s'])}", f"{cli['rrd_bytes'] / 1e6:.2g} MB"]],
            markdown,
        ))
    mujoco = figures.get("mujoco_rk4_step_us")
    target_rows = [
        [t.label, f"{t.relation} {t.limit:g}{t.space}{t.unit}", f"{_g(v)}{t.space}{t.unit}", t.check(v)]
        for t, v in checks
    ]
    parts.append(_table("Targets.", ["target", "limit", "measured", "status"], target_rows, markdown))
    measured = "not installed" if mujoco is None else f"{mujoco:.3g} µs per mj_step (Python loop included)"
    references = [*REFERENCES, f"MuJoCo measured here: {measured}"]
    parts.append("\n".join(["References (not measured here unless said):", *(f"  - {r}" for r in references)]))
    if failed:
        parts.append("\n".join(["FAILED (see the JSON for the whole message):",
                                 *(f"  - {m['name']}: {m['error'].splitlines()[0]}" for m in failed)]))
    return "\n\n".join(parts)

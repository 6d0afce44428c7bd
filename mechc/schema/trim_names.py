"""Validation of the ``trim:`` section's names and of the squareness of its problem (pure Python).

The trim problem (``mechc.linearize.trim_problem``) has one unknown per ``free`` name (a state, an
input or a parameter) and one equation per ``zero`` state (ẋ_i = 0) plus one per invariant row of
the model (``state_vector.invariant_rows``: constraint rows, quaternion unit norms). ``free``
defaults to every state; ``zero`` to every state, or, with invariant rows, to the independent
states (as many as the states less the rows: the solve picks them), so the default is square.
Validation refuses, each at the name in the file:

* a ``zero`` name that is not a state, or a ``free`` name that is no state, input or parameter
  (with what the name is, when it is a definition, an output or another section's name);
* a name listed twice in one list;
* a problem that is not square, with both counts and the names that would make it square.
"""

from __future__ import annotations

from ..errors import Diagnostic
from .hamiltonian_sections import momentum_name
from .names import KIND, NAMED_SECTIONS, RATE_SUFFIX, article, did_you_mean
from .state_vector import invariant_rows, state_names


def trim_diagnostics(model) -> list[Diagnostic]:
    """The problems of ``model``'s ``trim:`` section (none without one)."""
    spec = model.spec.trim
    if spec is None:
        return []
    states = state_names(model)
    inputs, parameters = tuple(model.inputs), tuple(model.parameters)
    source = model.source
    found: list[Diagnostic] = []
    zero = list(spec.zero) if spec.zero is not None else list(states)
    free = list(spec.free) if spec.free is not None else list(states)
    if spec.zero is not None:
        found += _names(model, "zero", zero, states, "is not a state; `zero` lists states whose derivative vanishes")
    if spec.free is not None:
        found += _names(model, "free", free, states + inputs + parameters,
                        "is not a state, input or parameter of the model")  # fmt: skip
    if found:
        return found
    rows = invariant_rows(model)
    zeroed = len(zero) if spec.zero is not None else len(states) - len(rows)  # default: the independent states'
    equations = zeroed + len(rows)
    if len(free) == equations:
        return []
    extra = f" ({zeroed} zeroed derivatives and {_count(len(rows), 'constraint row')})" if rows else ""
    message = (f"the trim problem has {_count(len(free), 'free variable')} for {_count(equations, 'equation')}"
               f"{extra}; it must be square")  # fmt: skip
    loc = ("trim", "free") if spec.free is not None else ("trim", "zero") if spec.zero is not None else ("trim",)
    listed = zero if spec.zero is not None else []
    hint = _squaring_hint(free, listed, equations, states, inputs + parameters)
    return [Diagnostic(message, source.key_span(source.deepest(loc)), hint)]


def _names(model, field: str, listed: list, known: tuple, what: str) -> list[Diagnostic]:
    source = model.source
    found, seen = [], set()
    for i, name in enumerate(listed):
        span = source.span(("trim", field, i))
        if name in seen:
            found.append(Diagnostic(f"`{name}` is listed twice in `trim: {field}`", span, "list each name once"))
        elif name not in known:
            found.append(Diagnostic(f"`{name}` {what}", span, _hint(model, name, known)))
        seen.add(name)
    return found


def _hint(model, name: str, known: tuple) -> str:
    stem = name.removesuffix(RATE_SUFFIX)
    if name != stem and momentum_name(stem) in known:  # a (q, p) model has no rate states
        return f"the states of a Hamiltonian model are its coordinates and momenta: did you mean `{momentum_name(stem)}`?"
    close = did_you_mean(name, known)
    declared = next((section for section in NAMED_SECTIONS if name in (model.source.data.get(section) or {})), None)
    if declared is not None and name not in known:
        kind = f"`{name}` is {article(KIND[declared])}"
        return f"{kind}; {close}" if close else f"{kind}; the names here are: {_list(known)}"
    return close or f"the names here are: {_list(known)}"


def _squaring_hint(free: list, zero: list, equations: int, states: tuple, others: tuple) -> str:
    """What to free or fix; ``zero`` is empty when the file lists none (its default cannot shrink)."""
    if len(free) > equations:
        k = len(free) - equations
        spare = [s for s in states if s not in zero]
        add = f", or add {_count(k, 'state')} to `zero` (of {_list(spare)})" if zero and len(spare) >= k else ""
        return f"remove {k} of {_list(free)} from `free`{add}"
    k = equations - len(free)
    spare = [s for s in states + others if s not in free]
    add = f"free {k} more of {_list(spare)}" if len(spare) >= k else "free more variables"
    return f"{add}, or remove {_count(k, 'state')} from `zero` ({_list(zero)})" if len(zero) >= k else add


def _list(names, most: int = 12) -> str:
    shown = ", ".join(f"`{n}`" for n in list(names)[:most])
    return shown + (f" and {len(names) - most} more" if len(names) > most else "")


def _count(k: int, noun: str) -> str:
    return f"{k} {noun}{'' if k == 1 else 's'}"

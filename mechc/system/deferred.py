"""Parts of the symbolic statement built on first use: a field that holds a ``Deferred`` is built when it is read.

A tree of bodies is simulated through the articulated-body recursion and the tree's own energy
(``derive/articulated_body.py``, ``codegen/kernels.py``); its expanded T, H, M = ∂²T/∂q̇² and
forcing f of M q̈ = f stay the statement of the equations (``mechc equations``, linearisation,
a mass-matrix kernel without the composite-rigid-body recursion) but cost most of a cold start
(4.2 s CPU of a 50-link chain). ``system/rigid_bodies.py`` stores them as ``Deferred`` values in
the ``MechanicalSystem`` and ``derive/lagrange.py`` passes them on to the ``EquationsOfMotion``.

Reading such a field of a class that inherits ``BuildsDeferred`` builds the value once (the
``Deferred`` keeps it, so every holder gets the same objects, in the same order of operations as
an eager build) and stores it in place of the ``Deferred``: callers see plain expressions and
nothing they compute changes. ``stored`` reads a field without building it; ``dataclasses.replace``
and ``==`` read every field and so build it.
"""

from __future__ import annotations

import threading
from typing import Any, Callable


class Deferred:
    """A value computed by ``build()`` on the first ``value()``, then kept (built once, also across threads)."""

    __slots__ = ("_build", "_value", "_lock")

    def __init__(self, build: Callable[[], Any]):
        self._build = build
        self._value = None
        self._lock = threading.Lock()

    @property
    def built(self) -> bool:
        return self._build is None

    def value(self) -> Any:
        if self._build is not None:
            with self._lock:
                if self._build is not None:
                    self._value = self._build()
                    self._build = None
        return self._value

    def __reduce__(self):  # a pickle or deep copy holds the value, never the closure
        return _value_of, (self.value(),)

    def __repr__(self) -> str:
        return f"Deferred({self._value!r})" if self.built else "Deferred(<not built>)"


def _value_of(value):
    return value


class BuildsDeferred:
    """For frozen dataclasses: reading a field that holds a ``Deferred`` builds it and stores the value."""

    __slots__ = ()

    def __getattribute__(self, name: str):
        value = object.__getattribute__(self, name)
        if type(value) is Deferred:
            value = value.value()
            object.__setattr__(self, name, value)
        return value


def stored(obj, name: str):
    """Field ``name`` of ``obj`` as stored: a ``Deferred`` stays one (and stays unbuilt)."""
    return object.__getattribute__(obj, name)


def pending(obj, name: str) -> bool:
    """Whether field ``name`` of ``obj`` holds a ``Deferred`` that nothing has built yet."""
    value = stored(obj, name)
    return type(value) is Deferred and not value.built


def same(a, b) -> bool:
    """``a is b``, where a ``Deferred`` that was built is the same as its value (nothing is built here)."""
    if type(a) is Deferred and a.built:
        a = a.value()
    if type(b) is Deferred and b.built:
        b = b.value()
    return a is b

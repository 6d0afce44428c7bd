"""A validated model: every name resolved, every expression parsed, nothing left to check.

Later stages trust a ``ValidModel``; they use ``location`` only to place the
errors that only they can find ("coordinate `theta` has no inertia").
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any
from dataclasses import dataclass, field
from typing import Literal

from ..errors import SourceSpan
from ..expr import Expression
from ..source import SourceDocument
from .integrators import DEFAULT as DEFAULT_INTEGRATOR
from .integrators import IntegratorName
from .model import ModelSpec
from .dynamics import Constraint as Constraint
from .dynamics import Dynamics, constraints_of
from .names import NAMED_SECTIONS

Direction = Literal[-1, 0, 1]
DIRECTIONS: dict[str, Direction] = {"falling": -1, "any": 0, "rising": 1}


@dataclass(frozen=True)
class Parameter:
    """A named constant with its default value."""

    value: float
    unit: str | None = None
    description: str | None = None


@dataclass(frozen=True)
class Coordinate:
    """A generalised coordinate with its initial value and initial rate (at the default parameters)."""

    initial: float = 0.0
    rate: float = 0.0
    unit: str | None = None
    description: str | None = None


@dataclass(frozen=True)
class StopCondition:
    """The run ends when ``expression`` crosses zero in ``direction`` (-1 falling, 0 any, +1 rising)."""

    name: str
    expression: Expression
    direction: Direction = 0


@dataclass(frozen=True)
class SimulationSettings:
    """How to simulate; ``step`` is the fixed step of the fixed-step integrators (``dt`` unless given)."""

    duration: float
    dt: float
    integrator: IntegratorName = DEFAULT_INTEGRATOR
    step: float | None = None
    rtol: float = 1e-8
    atol: float = 1e-10
    max_step: float | None = None  # dopri5's largest step (None: the whole duration)
    max_steps: int = 10_000_000
    constraint_projection: bool = False
    project_initial: bool = False
    constraint_tolerance: float = 1e-8

    def __post_init__(self) -> None:
        if self.step is None:
            object.__setattr__(self, "step", self.dt)


@dataclass(frozen=True)
class ValidModel:
    """The output of ``validate``: see the contract table in docs/architecture.md."""

    spec: ModelSpec
    source: SourceDocument
    name: str
    description: str
    parameters: dict[str, Parameter]
    coordinates: dict[str, Coordinate]
    definitions: dict[str, Expression]
    inputs: dict[str, Expression]
    outputs: dict[str, Expression]
    stop_conditions: tuple[StopCondition, ...]
    simulation: SimulationSettings
    dynamics: Dynamics
    """The formulation and its sections (energies, forces, constraints, bodies, controller): ``schema/dynamics.py``."""
    initial_expressions: Mapping[str, Expression] = field(default_factory=dict)
    """Initial values written as expressions of the parameters, by name (``q``, ``q_dot``, ``p_q``, a state).

    Their values at the default parameters are in ``coordinates`` (and the Hamiltonian
    sections); a run evaluates them at its own parameters (``schema.initial_values``).
    They are runtime inputs, like the parameter values: they never shape generated code.
    """
    output_units: dict[str, str] = field(default_factory=dict)
    """Output -> its declared unit (long form only)."""
    navigation: Any = None
    """``schema.navigation.Navigation``: the geodetic origin of a NED world and the tracked bodies, or None."""
    tables: dict = field(default_factory=dict)
    """Table name -> ``schema.tables.Table`` (grids and values read at validation, inline or from CSV)."""

    def location(self, loc: tuple) -> SourceSpan:
        """Where ``loc`` is in the model file.

        A declared name (``("coordinates", "theta")``, ``("forces", "theta")``) and
        a section (``("lagrangian",)``) give the span of their key; a scalar gives
        the span of its value (``("lagrangian", "kinetic")``); a loc that is not in
        the file gives its deepest existing parent.
        """
        loc = self.source.deepest(tuple(loc))
        where = self.source.locations[loc]
        if (len(loc) == 2 and loc[0] in (*NAMED_SECTIONS, "forces")) or not where.is_scalar:
            return self.source.key_span(loc)
        return self.source.span(loc)

    def stop_location(self, name: str) -> SourceSpan:
        """Where the stop condition ``name`` is written."""
        for index, stop in enumerate(self.stop_conditions):
            if stop.name == name:
                return self.source.span(("simulate", "stop_when", index))
        return self.source.span(("simulate", "stop_when"))

    def constraint_location(self, name: str) -> SourceSpan:
        """Where the expression of the constraint ``name`` is written."""
        for constraint in constraints_of(self.dynamics):
            if constraint.name == name:
                return self.source.span(("constraints", constraint.index, constraint.kind))
        return self.source.span(("constraints",))

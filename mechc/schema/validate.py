"""Stage 2: check a model file completely and return a ``ValidModel``.

Pydantic checks the structure and the types; the cross-reference pass checks
names, expressions and the relations between fields.  Both always run, so one
``ModelError`` lists every problem of the file, in the order of the file.
"""

from __future__ import annotations

from pydantic import ValidationError

from ..errors import Diagnostic, ModelError
from ..source import SourceDocument
from .cross_reference import References, cross_reference
from .model import FORMAT_VERSION, CoordinateSpec, ModelSpec, OutputSpec, ParameterSpec
from .names import rate_name
from .pydantic_errors import diagnostics_from_validation_error
from .trim_names import trim_diagnostics
from .valid_model import Coordinate, Parameter, SimulationSettings, ValidModel


def validate(source: SourceDocument) -> ValidModel:
    """The validated model of ``source``; ``ModelError`` with all diagnostics otherwise."""
    _require_known_version(source)
    diagnostics: list[Diagnostic] = []
    spec: ModelSpec | None = None
    try:
        spec = ModelSpec.model_validate(source.data)
    except ValidationError as error:
        diagnostics.extend(diagnostics_from_validation_error(error, source))
    references = cross_reference(source, diagnostics)
    if diagnostics or spec is None:
        raise ModelError(_in_file_order(diagnostics))
    assert references.dynamics is not None, "a model without problems has a dynamics spec"
    model = _valid_model(spec, source, references)
    if problems := trim_diagnostics(model):  # names of the state vector: known once the rest is valid
        raise ModelError(_in_file_order(problems))
    return model


def _require_known_version(source: SourceDocument) -> None:
    """A file of another format version is reported alone: its other fields mean other things."""
    version = source.data.get("mechc")
    if isinstance(version, int) and not isinstance(version, bool) and version != FORMAT_VERSION:
        raise ModelError(
            Diagnostic(
                f"unsupported model format version {version}; this mechc reads version {FORMAT_VERSION}",
                source.span(("mechc",)),
                "write `mechc: 1`, or use the mechc release that writes this version",
            )
        )


def _in_file_order(diagnostics: list[Diagnostic]) -> list[Diagnostic]:
    unique = list(dict.fromkeys(diagnostics))
    return sorted(unique, key=lambda d: (d.span.line, d.span.column) if d.span else (0, 0))


def _valid_model(spec: ModelSpec, source: SourceDocument, references: References) -> ValidModel:
    settings = spec.simulate
    return ValidModel(
        spec=spec,
        source=source,
        name=spec.name,
        description=spec.description or "",
        parameters={name: _parameter(value) for name, value in spec.parameters.items()},
        coordinates={name: _coordinate(name, value, references.initial_values.values)
                     for name, value in spec.coordinates.items()},  # fmt: skip
        definitions=references.definitions,
        inputs=references.inputs,
        tables=dict(references.tables),
        navigation=references.navigation,
        outputs=references.outputs,
        stop_conditions=tuple(references.stop_conditions),
        simulation=SimulationSettings(
            duration=float(settings.duration),
            dt=float(settings.dt),
            integrator=settings.integrator,
            step=float(settings.step) if settings.step is not None else float(settings.dt),
            rtol=float(settings.rtol),
            atol=float(settings.atol),
            max_step=float(settings.max_step) if settings.max_step is not None else None,
            max_steps=int(settings.max_steps),
            constraint_projection=bool(settings.constraint_projection),
            project_initial=bool(settings.project_initial),
            constraint_tolerance=float(settings.constraint_tolerance),
        ),
        dynamics=references.dynamics,
        initial_expressions=dict(references.initial_values.expressions),
        output_units={name: value.unit for name, value in spec.outputs.items()
                      if isinstance(value, OutputSpec) and value.unit},  # fmt: skip
    )


def _parameter(value: float | ParameterSpec) -> Parameter:
    if isinstance(value, ParameterSpec):
        return Parameter(float(value.value), value.unit, value.description)
    return Parameter(float(value))


def _coordinate(name: str, value: float | str | CoordinateSpec, initial: dict[str, float]) -> Coordinate:
    """The coordinate with its initial values at the default parameters (expressions evaluated)."""
    unit, description = (value.unit, value.description) if isinstance(value, CoordinateSpec) else (None, None)
    return Coordinate(initial.get(name, 0.0), initial.get(rate_name(name), 0.0), unit, description)

"""Stage 2: the model format (pydantic), validation and the validated model.

Imports neither sympy, symengine, numba nor rerun, so that ``mechc validate`` is fast.
The names below are loaded on first use (PEP 562): importing a light submodule such as
``mechc.schema.integrators`` (the command line's help texts) does not build the pydantic
models (0.25 s), so ``mechc check -j N`` forks its workers that much sooner.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy_names import lazy_names

_WHERE = {
    "FORMAT_VERSION": "model",
    "CoordinateSpec": "model",
    "LagrangianSpec": "model",
    "ModelSpec": "model",
    "ParameterSpec": "model",
    "SimulateSpec": "simulate_spec",
    "StopConditionSpec": "simulate_spec",
    "rate_name": "names",
    "validate": "validate",
    "Coordinate": "valid_model",
    "Parameter": "valid_model",
    "SimulationSettings": "valid_model",
    "StopCondition": "valid_model",
    "ValidModel": "valid_model",
}

__all__ = sorted(_WHERE)

if TYPE_CHECKING:  # pragma: no cover
    from .model import FORMAT_VERSION as FORMAT_VERSION
    from .model import CoordinateSpec as CoordinateSpec
    from .model import LagrangianSpec as LagrangianSpec
    from .model import ModelSpec as ModelSpec
    from .model import ParameterSpec as ParameterSpec
    from .names import rate_name as rate_name
    from .simulate_spec import SimulateSpec as SimulateSpec
    from .simulate_spec import StopConditionSpec as StopConditionSpec
    from .valid_model import Coordinate as Coordinate
    from .valid_model import Parameter as Parameter
    from .valid_model import SimulationSettings as SimulationSettings
    from .valid_model import StopCondition as StopCondition
    from .valid_model import ValidModel as ValidModel
    from .validate import validate as validate


__getattr__, __dir__ = lazy_names(__name__, _WHERE)

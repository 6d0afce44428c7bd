"""Stage 2: the model format (pydantic), validation and the validated model.

Imports neither sympy, symengine, numba nor rerun, so that ``mechc validate`` is fast.
"""

from __future__ import annotations

from .model import FORMAT_VERSION as FORMAT_VERSION
from .model import CoordinateSpec as CoordinateSpec
from .model import LagrangianSpec as LagrangianSpec
from .model import ModelSpec as ModelSpec
from .model import ParameterSpec as ParameterSpec
from .model import SimulateSpec as SimulateSpec
from .model import StopConditionSpec as StopConditionSpec
from .names import rate_name as rate_name
from .validate import validate as validate
from .valid_model import Coordinate as Coordinate
from .valid_model import Parameter as Parameter
from .valid_model import SimulationSettings as SimulationSettings
from .valid_model import StopCondition as StopCondition
from .valid_model import ValidModel as ValidModel

__all__ = [
    "FORMAT_VERSION",
    "Coordinate",
    "CoordinateSpec",
    "LagrangianSpec",
    "ModelSpec",
    "Parameter",
    "ParameterSpec",
    "SimulateSpec",
    "SimulationSettings",
    "StopCondition",
    "StopConditionSpec",
    "ValidModel",
    "rate_name",
    "validate",
]

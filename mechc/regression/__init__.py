"""CI regression runs: a model's declared ``checks:``, the default checks and golden runs.

``check_model(path)`` compiles and runs one model and returns a :class:`ModelReport` of
:class:`CheckResult` items; ``mechc check`` and the pytest plugin are built on it.
"""

from __future__ import annotations

from .check import CheckResult as CheckResult
from .runner import ModelReport as ModelReport
from .runner import RunOptions as RunOptions
from .runner import check_model as check_model

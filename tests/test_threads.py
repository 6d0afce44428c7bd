"""Models run side by side in threads: the drivers release the GIL and share no state between runs."""

from __future__ import annotations

import threading

import numpy as np

from .conftest import MODELS


def test_drivers_run_without_the_gil():
    """Each driver is machine code (its C entry point) called through a ctypes CFUNCTYPE function, which
    releases the GIL for the call (a PYFUNCTYPE one would hold it)."""
    import ctypes

    from mechc.simulate.driver_module import entry_point
    from mechc.simulate.integrators.names import registered_integrators

    for cls in registered_integrators():
        function = entry_point(cls.DRIVER + "_c").function
        assert not type(function)._flags_ & ctypes._FUNCFLAG_PYTHONAPI, cls.DRIVER


def test_two_models_in_two_threads_give_the_runs_they_give_alone():
    from mechc.pipeline import compile_model

    pendulum, double = compile_model(MODELS / "pendulum.yaml"), compile_model(MODELS / "double_pendulum.yaml")
    jobs = {"short": (pendulum, {"l": 0.5}), "long": (pendulum, {"l": 2.0}), "double": (double, {})}
    alone = {name: model.simulate(integrator="rk4", duration=2.0, parameters=p) for name, (model, p) in jobs.items()}
    together: dict = {}

    def run(name: str) -> None:
        model, parameters = jobs[name]
        together[name] = model.simulate(integrator="rk4", duration=2.0, parameters=parameters)

    threads = [threading.Thread(target=run, args=(name,)) for name in jobs]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for name in jobs:
        np.testing.assert_array_equal(together[name].states, alone[name].states)
        np.testing.assert_array_equal(together[name].observed, alone[name].observed)

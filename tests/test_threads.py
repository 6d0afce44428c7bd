"""Models run side by side in threads: the drivers release the GIL and share no state between runs."""

from __future__ import annotations

import threading

import numpy as np

from .conftest import MODELS


def test_drivers_are_compiled_without_the_gil():
    from mechc.simulate.driver_module import driver_module
    from mechc.simulate.integrators.names import registered_integrators

    module = driver_module()
    for cls in registered_integrators():
        assert getattr(module, cls.DRIVER).targetoptions.get("nogil") is True, cls.DRIVER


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

"""Sweeps: the rows are the single runs, the grids and draws follow their rules, blow-ups are rows."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

from mechc.errors import ModelError
from mechc.sweep.description import check_sweep
from mechc.sweep.plan import plan_sweep

PERIOD_RTOL = 1e-4  # small-angle period at theta0 = 0.01: the amplitude correction is theta0²/16 = 6e-6


def _final(name):
    return lambda run: run.column(name)[-1]


def _period(run) -> float:
    """The mean time between falling zero crossings of theta (linear between rows)."""
    theta, t = run.column("theta"), run.times
    k = np.flatnonzero((theta[:-1] > 0) & (theta[1:] <= 0))
    crossings = t[k] + theta[k] / (theta[k] - theta[k + 1]) * (t[k + 1] - t[k])
    return float(np.mean(np.diff(crossings)))


def test_a_sweeps_rows_are_the_single_runs_bit_for_bit(compiled_models):
    model = compiled_models("double_pendulum")
    l2 = [0.5, 1.0, 1.5, 2.0, 2.5]
    theta1 = [0.1, 0.5, 1.0, 1.5, 2.0]
    table = model.sweep(parameters={"l2": l2}, initial_state={"theta1": theta1}, duration=1.0, threads=2,
                        summaries={"theta2_final": _final("theta2"), "E_final": _final("E")})  # fmt: skip
    assert table.column("run").to_pylist() == list(range(5))
    for k in range(5):
        alone = model.simulate(parameters={"l2": l2[k]}, initial_state={"theta1": theta1[k]}, duration=1.0)
        assert table.column("l2")[k].as_py() == l2[k] and table.column("theta1")[k].as_py() == theta1[k]
        assert table.column("theta2_final")[k].as_py() == alone.column("theta2")[-1]
        assert table.column("E_final")[k].as_py() == alone.column("E")[-1]
        assert table.column("steps")[k].as_py() == alone.steps
        assert table.column("outcome")[k].as_py() == alone.outcome.name == "finished"


def test_a_pendulum_sweep_of_l_gives_the_small_angle_periods(compiled_models):
    model = compiled_models("pendulum")
    lengths = [0.25, 0.5, 1.0, 2.0, 4.0]
    table = model.sweep(description={"product": {"l": lengths, "theta": [0.01]}}, duration=12.0,
                        summaries={"period": _period})  # fmt: skip
    for l, period in zip(table.column("l").to_pylist(), table.column("period").to_pylist()):
        assert period == pytest.approx(2 * math.pi * math.sqrt(l / 9.81), rel=PERIOD_RTOL)


def test_product_varies_the_first_entry_slowest_and_zip_pairs():
    plan = plan_sweep({"product": {"a": [1, 2], "zip": {"b": [10, 20, 30], "c": {"linspace": [0, 1, 3]}}}})
    assert plan.runs == 6
    assert plan.values["a"].tolist() == [1, 1, 1, 2, 2, 2]
    assert plan.values["b"].tolist() == [10, 20, 30, 10, 20, 30]
    assert plan.values["c"].tolist() == [0, 0.5, 1, 0, 0.5, 1]
    assert plan_sweep({"zip": {"a": {"logspace": [1, 100, 3]}}}).values["a"] == pytest.approx([1, 10, 100])


def test_a_seed_reproduces_every_draw_and_another_seed_does_not():
    def draws(seed):
        return plan_sweep({"seed": seed, "zip": {"random": {"runs": 50, "a": {"normal": [1.0, 0.1]},
                                                              "b": {"lognormal": [0.0, 0.5]}}}}).values  # fmt: skip

    first, again, other = draws(7), draws(7), draws(8)
    for name in ("a", "b"):
        np.testing.assert_array_equal(first[name], again[name])
        assert not np.array_equal(first[name], other[name])
    assert np.all(first["b"] > 0)


def test_a_latin_hypercube_hits_every_stratum_of_every_name_once():
    runs = 200
    plan = plan_sweep({"seed": 1, "latin_hypercube": {"runs": runs, "a": {"uniform": [2.0, 4.0]},
                                                      "b": {"normal": [0.0, 1.0]}}})  # fmt: skip
    from scipy.special import ndtr

    strata_a = np.floor((plan.values["a"] - 2.0) / 2.0 * runs).astype(int)
    strata_b = np.floor(ndtr(plan.values["b"]) * runs).astype(int)
    assert sorted(strata_a) == list(range(runs)) and sorted(strata_b) == list(range(runs))


def test_truncated_normal_draws_stay_within_their_bounds_with_the_right_mean():
    values = plan_sweep({"seed": 2, "random": {"runs": 20000, "a": {"truncated_normal": [0.0, 1.0, 0.0, 5.0]}}}).values["a"]
    assert values.min() >= 0.0 and values.max() <= 5.0
    assert values.mean() == pytest.approx(math.sqrt(2 / math.pi), abs=0.02)  # half-normal mean, 4 sigma of 20000 draws


def test_a_run_that_blows_up_or_is_refused_is_a_row_and_the_others_finish(compiled_models):
    model = compiled_models("pendulum")
    table = model.sweep(parameters={"l": [1.0, 1e-160, 2.0], "m": [1.0, 1.0, -1.0]}, duration=0.5, integrator="rk4",
                        summaries={"theta_final": _final("theta")})  # fmt: skip
    assert table.column("outcome").to_pylist() == ["finished", "non_finite_state", "singular_mass_matrix"]
    assert "`theta` became NaN" in table.column("outcome_detail")[1].as_py()
    assert table.column("theta_final")[0].as_py() == model.simulate(duration=0.5, integrator="rk4").column("theta")[-1]
    bodies = compiled_models("double_pendulum_bodies")
    table = bodies.sweep(parameters={"m1": [1.0, -1.0]}, duration=0.1)
    assert table.column("outcome").to_pylist() == ["finished", "refused"]
    assert "mass of `rod1` is negative" in table.column("outcome_detail")[1].as_py()


def test_unknown_names_and_bad_arguments_are_located_problems():
    names = ("m1", "l2", "theta1", "theta1_dot")
    found = check_sweep({"product": {"l3": [1.0], "m1": [], "random": {"runs": 3, "theta1": {"normal": [0, -1]}}}},
                        names, lambda loc, key: None)  # fmt: skip
    messages = [d.message for d in found]
    assert any("`l3` is not a parameter" in m for m in messages)
    assert any(d.hint == "did you mean `l2`?" for d in found)
    assert any("grid of `m1` is empty" in m for m in messages)
    assert any("positive std" in m for m in messages)


def test_a_compiled_model_pickles_and_rebuilds_from_the_cache(compiled_models):
    model = compiled_models("pendulum")
    rebuilt = pickle.loads(pickle.dumps(model))
    assert rebuilt.content_hash == model.content_hash
    np.testing.assert_array_equal(rebuilt.simulate(duration=0.5).states, model.simulate(duration=0.5).states)


def test_a_sweep_with_a_description_error_raises_before_running(compiled_models):
    with pytest.raises(ModelError, match="not a parameter"):
        compiled_models("pendulum").sweep(description={"product": {"lenght": [1.0]}})


def test_summaries_of_mechc_summaries_are_the_reductions_of_the_single_runs(compiled_models):
    model = compiled_models("pendulum")
    table = model.sweep(parameters={"l": [0.5, 2.0]}, duration=2.0, summaries=[
        {"name": "E_drift", "quantity": "E", "reduction": "drift"},
        {"name": "bob_low", "quantity": "bob_y", "reduction": "min"},
        {"name": "swing", "quantity": "l*theta", "reduction": "max_abs"}])  # fmt: skip
    for k, l in enumerate((0.5, 2.0)):
        run = model.simulate(parameters={"l": l}, duration=2.0)
        E = run.column("E")
        assert table.column("E_drift")[k].as_py() == float(np.max(np.abs(E - E[0])))
        assert table.column("bob_low")[k].as_py() == float(np.min(run.column("bob_y")))
        assert table.column("swing")[k].as_py() == float(np.max(np.abs(l * run.column("theta"))))


def test_a_summary_naming_an_unknown_column_is_a_located_error_before_any_run(compiled_models):
    with pytest.raises(ModelError, match="unknown name `thta`") as raised:
        compiled_models("pendulum").sweep(parameters={"l": [1.0]}, summaries=[
            {"name": "s", "quantity": "thta", "reduction": "max"}])  # fmt: skip
    assert "did you mean `theta`?" in raised.value.format()


def test_the_monte_carlo_disk_spreads_its_heading_as_the_uncertainties_propagate(compiled_models):
    """psi(T) = psi_dot(0) T + tau3 T² / (2 J_z), J_z = m r²/4 (notes eq. 4.123): each row, and the spread
    σ_psi / (psi - psi_dot(0) T) = sqrt((σ_tau/tau)² + (σ_m/m)² + (2 σ_r/r)²) to first order."""
    model = compiled_models("rolling_disk_monte_carlo")
    description = dict(model.model.source.data["sweep"])
    description["random"] = {**description["random"], "runs": 1000}
    table = model.sweep(description=description)
    assert set(table.column("outcome").to_pylist()) == {"finished"}
    T = 10.0
    m, r, tau = (table.column(name).to_numpy() for name in ("m", "r", "tau3_0"))
    heading = table.column("heading").to_numpy()
    np.testing.assert_allclose(heading, 0.5 * T + tau * T**2 / (2 * m * r**2 / 4), rtol=1e-8)
    turned = 0.02 * T**2 / (2 * 1.5 * 0.3**2 / 4)
    spread = turned * math.sqrt((0.001 / 0.02) ** 2 + (0.03 / 1.5) ** 2 + (2 * 0.003 / 0.3) ** 2)
    assert np.std(heading) == pytest.approx(spread, rel=0.08)  # 1000 draws: the std's sampling error is 2.2 %
    assert np.mean(heading) == pytest.approx(0.5 * T + turned, abs=4 * spread / math.sqrt(1000) + 0.03)
    assert np.max(table.column("constraint_drift").to_numpy()) < 1e-8  # rolling without slip in every run


def test_state_only_summaries_skip_the_observed_quantities_and_give_the_same_values(compiled_models):
    from mechc.sweep.plan import from_columns
    from mechc.sweep.runner import SweepRunner
    from mechc.sweep.summaries import summary_function

    model = compiled_models("double_pendulum")
    names, summarize, observed = summary_function(model, [{"name": "theta2_max", "quantity": "theta2", "reduction": "max_abs"},
                                                          {"name": "reach", "quantity": "l2*sin(theta1)", "reduction": "max"}])  # fmt: skip
    assert names == ("theta2_max", "reach") and observed is False
    assert summary_function(model, [{"name": "E_drift", "quantity": "E", "reduction": "drift"}])[2] is True
    kept = {}
    runner = SweepRunner(model, from_columns({"l2": [0.7, 1.3]}), summaries=summarize, summary_names=names,
                         keep=lambda k, run: kept.__setitem__(k, run), observe=observed, duration=2.0)  # fmt: skip
    result = runner.run()
    assert kept[0].observed_names == () and kept[0].observed.shape[1] == 0
    for k, l2 in enumerate((0.7, 1.3)):
        alone = model.simulate(parameters={"l2": l2}, duration=2.0)
        np.testing.assert_array_equal(kept[k].states, alone.states)
        assert result.summaries[k, 0] == float(np.max(np.abs(alone.column("theta2"))))
        assert result.summaries[k, 1] == float(np.max(l2 * np.sin(alone.column("theta1"))))


def test_sweep_summaries_read_body_columns_and_the_lambda_aliases(compiled_models):
    """The rod pendulum released at rest at θ0 = 0.3: at the bottom ω_z = θ̇ is the largest, with
    I_pivot θ̇² / 2 = m g (l/2)(1 − cos θ0), I_pivot = m l²/3: max |rod.wz| = sqrt(3 g (1 − cos θ0) / l)
    (rows 10 ms apart: within ½ ω² (5 ms)² = 2e-4 of it). The rolling cylinder's no-slip force is
    λ = −m g sin α / 2 (notes eq. 4.107) at every row, whatever α."""
    rod = compiled_models("rigid_rod_pendulum")
    table = rod.sweep(parameters={"l": [0.5, 0.9]}, duration=2.0, summaries=[
        {"name": "spin", "quantity": "rod.wz", "reduction": "max_abs"},
        {"name": "spin_is_rate", "quantity": "rod.wz - theta_dot", "reduction": "max_abs"}])  # fmt: skip
    for k, l in enumerate((0.5, 0.9)):
        assert table.column("spin")[k].as_py() == pytest.approx(math.sqrt(3 * 9.81 * (1 - math.cos(0.3)) / l), rel=3e-4)
        assert table.column("spin_is_rate")[k].as_py() == pytest.approx(0.0, abs=1e-12)
    cylinder = compiled_models("cylinder_on_slope_dependent")
    summaries = [{"name": "force", "quantity": "lambda_no_slip / (m*g*sin(alpha))", "reduction": "mean"}]
    from mechc.sweep.summaries import summary_function

    assert summary_function(cylinder, summaries)[2] is True  # λ is observed: those runs keep their observed columns
    table = cylinder.sweep(parameters={"alpha": [0.2, 0.4]}, summaries=summaries)
    np.testing.assert_allclose(table.column("force").to_numpy(), -0.5, rtol=1e-6)

"""The measured inputs' noise in output error's bounds (errors in the variables)."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from aerosim import ParameterSet
from aerosim.ident.output_error import Manoeuvre, identify_output_error, input_noise_covariance, input_noise_sigma
from aerosim.vehicle import Vehicle

from conftest import ROOT

C172 = ROOT / "aircraft" / "c172"


def test_the_share_is_the_mean_square_of_the_linearised_shifts():
    """Residuals that change by J d_k move the least-squares estimate by -d_k: the share is the
    mean of d_k d_k^T, uncentred (numpy's lstsq as the reference)."""
    rng = np.random.default_rng(3)
    J = rng.normal(size=(200, 4))
    base = rng.normal(size=200)
    d = rng.normal(size=(6, 4)) + [0.5, 0, 0, 0]
    perturbed = [base + J @ dk for dk in d]
    cov = input_noise_covariance(J, np.linalg.inv(J.T @ J), base, perturbed)
    shifts = np.array([np.linalg.lstsq(J, -(r - base), rcond=None)[0] for r in perturbed])
    np.testing.assert_allclose(shifts, -d, atol=1e-10)
    np.testing.assert_allclose(cov, d.T @ d / len(d), atol=1e-10)


def test_the_inputs_noise_comes_from_the_sensors_with_their_hold():
    from aerosim.world import fly

    vehicle = Vehicle.load(C172)
    part = fly("longitudinal", seed=1, aircraft_dir=C172, duration_s=2.0).measured.frame
    sigma = input_noise_sigma(vehicle, part)
    assert sigma["elevator_rad"] == (pytest.approx(0.0009), 1)        # 100 Hz surfaces in a 100 Hz record
    assert sigma["thrust_n"] == (pytest.approx(25.0), 5)              # a 20 Hz engine sensor


@pytest.fixture(scope="module")
def elevator_3211():
    from aerosim.world import fly

    f = fly("multistep", seed=100, aircraft_dir=C172)
    return f.measured, ParameterSet.from_dict(f.truth["parameters"])


def test_output_error_adds_the_inputs_noise_to_its_corrected_bounds(elevator_3211):
    flight, _ = elevator_3211
    vehicle, prior = Vehicle.load(C172), ParameterSet.load(C172 / "params" / "preflight.json")
    m = [Manoeuvre(flight, 1.0, 13.0, "3211")]
    res = identify_output_error(m, vehicle, prior, axes="longitudinal", input_noise_draws=4)
    assert res.input_noise_draws == 4
    np.testing.assert_allclose(res.std_corrected, np.hypot(res.std_coloured, res.std_input_noise), rtol=1e-9)
    de = res.names.index("Cm.F_e1.F0")
    assert res.std_input_noise[de] > 0.2 * res.std_coloured[de]
    # a vehicle whose surface and thrust sensors are exact has no input noise to draw: no share
    exact = copy.deepcopy(vehicle)
    for s in exact.sensors:
        for c in ("elevator_rad", "aileron_left_rad", "aileron_right_rad", "rudder_rad", "thrust_n"):
            s.noise.pop(c, None)
    assert input_noise_sigma(exact, flight.frame) == {}


def test_a_pass_ends_when_its_steps_stop_lowering_the_cost(elevator_3211, monkeypatch):
    """The stop of each Gauss-Newton pass (:data:`COST_TOLERANCE`) against running every pass to its
    evaluation budget: fewer replays, the same estimates (to 1 % of a bound) and bounds."""
    import aerosim.ident.output_error as oe

    flight, _ = elevator_3211
    vehicle, prior = Vehicle.load(C172), ParameterSet.load(C172 / "params" / "preflight.json")
    m = [Manoeuvre(flight, 1.0, 13.0, "3211")]
    res = identify_output_error(m, vehicle, prior, axes="longitudinal", input_noise_draws=0)
    monkeypatch.setattr(oe, "COST_TOLERANCE", 0.0)
    full = identify_output_error(m, vehicle, prior, axes="longitudinal", input_noise_draws=0)
    assert res.names == full.names and res.replays < full.replays, (res.replays, full.replays)
    gap = np.abs(res.estimate - full.estimate) / full.std_corrected
    assert gap.max() < 0.01, dict(zip(res.names, np.round(gap, 4)))
    np.testing.assert_allclose(res.std_corrected, full.std_corrected, rtol=0.01)

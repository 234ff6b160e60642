"""aerosim's output error against a textbook estimator written apart from it (tests/textbook_oe.py).

The reference integrates its own six-degree-of-freedom equations (no JSBSim, no aerosim.ident,
no aerosim.replay); it shares with aerosim only the vehicle description and the gains' Mach
functions. The fast tests check that the two describe the same aerodynamics; the slow one runs
both estimators on one synthetic c172 multistep and compares them with each other and with the
truth the world flew.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerosim import AeroState, ParameterSet, StructuredAeroModel
from aerosim.aero import wind_to_body
from aerosim.vehicle import Vehicle

from conftest import ROOT
from textbook_oe import OUTPUTS, TextbookOutputError

C172 = ROOT / "aircraft" / "c172"


@pytest.fixture(scope="module")
def c172():
    return Vehicle.load(C172), ParameterSet.load(C172 / "params" / "preflight.json")


def _flight_stub(n=50):
    import pandas as pd

    t = np.arange(n) * 0.01
    cols = {c: np.zeros(n) for c in OUTPUTS}
    cols.update(time_s=t, tas_m_s=np.full(n, 55.0), h_m=np.full(n, 1500.0), psi_rad=np.zeros(n),
                elevator_rad=np.zeros(n), aileron_left_rad=np.zeros(n), aileron_right_rad=np.zeros(n),
                rudder_rad=np.zeros(n), thrust_n=np.full(n, 1000.0))
    return pd.DataFrame(cols)


def test_the_reference_model_is_aerosims_model(c172):
    """Coefficients, forces and moments of the reference at random states equal aerosim's."""
    vehicle, params = c172
    tb = TextbookOutputError(_flight_stub(), vehicle, params, params.free_names, 0.0, 0.4)
    rng = np.random.default_rng(4)
    n = 40
    V = rng.uniform(40, 70, n)
    alpha, beta = rng.uniform(-0.1, 0.2, n), rng.uniform(-0.1, 0.1, n)
    p, q, r = rng.normal(0, 0.3, (3, n))
    X = np.array([V * np.cos(alpha) * np.cos(beta), V * np.sin(beta), V * np.sin(alpha) * np.cos(beta), p, q, r,
                  np.zeros(n), np.zeros(n), np.zeros(n), np.full(n, 1500.0)])
    tb.de[:], tb.da[:], tb.dr[:] = 0.03, -0.02, 0.05      # every half step: one control state
    tb.thrust[:] = 0.0
    Fx, Fy, Fz, Mx, My, Mz = tb._loads(X, np.tile(tb.f0[:, None], (1, n)), 0)
    from textbook_oe import isa

    rho, a = isa(1500.0)
    L = vehicle.length_m
    state = AeroState.from_mapping({"mach": V / a, "alpha": alpha, "beta": beta, "p_hat": p * L / V,
                                    "q_hat": q * L / V, "r_hat": r * L / V, "de": np.full(n, 0.03),
                                    "da": np.full(n, -0.02), "dr": np.full(n, 0.05)})
    c = StructuredAeroModel(params).coefficients(state)
    qS = 0.5 * rho * V ** 2 * vehicle.area_m2
    X_ref, Y_ref, Z_ref = (qS * k for k in wind_to_body(c.CD, c.CS, c.CL, alpha, beta))
    np.testing.assert_allclose(np.array([Fx, Fy, Fz]), np.array([X_ref, Y_ref, Z_ref]), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(np.array([Mx, My, Mz]), qS * L * np.array([c.Cl, c.Cm, c.Cn]), rtol=1e-6, atol=1e-6)


@pytest.mark.slow
def test_output_error_against_the_textbook_on_a_c172_multistep(c172, tmp_path):
    """Both estimators on the same flight and the same 27 free parameters (seed 31), all 60 s.

    Measured: the textbook simulation at the truth reproduces the record to within its sensors'
    noise (so the world flies what truth/ says); the two estimators agree within 1.26 of aerosim's
    corrected sigma (median 0.45; 2.27 / 0.56 of the coloured-residual bound), and each has at least
    80 % of the parameters within 2 corrected sigma of the truth. With the world's exact inputs the
    same fit agrees to 0.09 (test below): what remains is the measured inputs' noise, whose effect
    on the estimates depends on how each simulation reconstructs the inputs between samples
    (aerosim alone moves C_D0 by 0.3 sigma between its 1/120-s and 1/100-s steps; the surfaces'
    noise makes 1.05 of the gap, the thrust's 0.45). On the 3-2-1-1 alone the two agree to 0.13.
    """
    from aerosim.flightdata import FlightData
    from aerosim.ident.output_error import Manoeuvre, identify_output_error
    from aerosim.world import fly

    vehicle, prior = c172
    flight = fly("multistep", seed=31, aircraft_dir=C172)
    flight.write(tmp_path / "f")
    truth = ParameterSet.from_dict(json.loads((tmp_path / "f" / "truth" / "truth.json").read_text())["parameters"])
    data = FlightData.read(tmp_path / "f" / "flight.csv")
    names = prior.free_names
    tb = TextbookOutputError(data.frame, vehicle, prior, names, 0.0, 60.0)
    at_truth = tb.f0.copy()
    at_truth[tb.est_index] = [truth.value(n) for n in names]
    y = tb.simulate(at_truth[None], np.zeros((1, 8)))[0]
    for i, c in enumerate(OUTPUTS):
        rms = float(np.sqrt(np.mean((tb.measured[:, i] - y[:, i]) ** 2)))
        assert rms < 2.0 * tb.noise[i], (c, rms, tb.noise[i])
    ref = tb.fit()
    res = identify_output_error([Manoeuvre(data, 0.0, 60.0, "multistep")], vehicle, prior, names=names)
    sd = res.std_corrected
    gap = (res.estimate - ref.estimate) / sd
    assert np.all(np.abs(gap) < 1.5) and np.median(np.abs(gap)) < 0.6, dict(zip(names, np.round(gap, 2)))
    t = np.array([truth.value(n) for n in names])
    assert np.mean(np.abs((res.estimate - t) / sd) < 2.0) >= 0.8
    assert np.mean(np.abs((ref.estimate - t) / sd) < 2.0) >= 0.8


@pytest.mark.slow
def test_output_error_agrees_with_the_textbook_when_the_inputs_are_exact(c172):
    """The same flight (seed 31, every output noisy) with its measured inputs replaced by the world's
    exact surface positions and thrust: the two estimators then agree to a median 0.04 and a worst
    0.09 of aerosim's corrected sigma (0.08 / 0.23 of the coloured-residual bound, which both
    estimators have; measured), against 0.45 / 1.26 with the noisy inputs (the test above)."""
    from aerosim.flightdata import FlightData
    from aerosim.ident.output_error import Manoeuvre, identify_output_error
    from aerosim.world import fly

    vehicle, prior = c172
    noisy = fly("multistep", seed=31, aircraft_dir=C172)
    exact = fly("multistep", seed=31, aircraft_dir=C172, noise=False)
    frame = noisy.measured.frame.copy()
    inputs = [s.channel for s in vehicle.surfaces] + ["thrust_n"]
    assert np.allclose(frame["time_s"], exact.measured.frame["time_s"])
    for c in inputs:
        assert 0 < np.std(frame[c] - exact.measured.frame[c]) < 30.0, c    # the noise being removed
        frame[c] = exact.measured.frame[c].to_numpy()
    data = FlightData(frame, dict(noisy.measured.meta))
    names = prior.free_names
    ref = TextbookOutputError(data.frame, vehicle, prior, names, 0.0, 60.0).fit()
    res = identify_output_error([Manoeuvre(data, 0.0, 60.0, "multistep")], vehicle, prior, names=names)
    gap = np.abs(res.estimate - ref.estimate) / res.std_corrected
    assert np.median(gap) < 0.1 and np.max(gap) < 0.3, dict(zip(names, np.round(gap, 2)))


@pytest.mark.slow
def test_corrected_bounds_cover_the_truth_on_twenty_elevator_3211s():
    """The elevator 3-2-1-1 of the c172 multistep (1-13 s, longitudinal fit) on 20 seeds: the
    corrected Cramér-Rao bounds cover the truth at 2 sigma for 80-99 % of the identified parameters,
    the conventional ones for fewer. Measured: 94.4 % corrected (the coloured-residual bound and the
    inputs' noise share), 86.7 % with the coloured-residual bound alone, 78.3 % conventional (180
    identified estimates). The whole multistep (all axes, seeds 100-119): 95.6 %, 76.2 % and 60.1 %
    of 429."""
    from aerosim.bench import output_error_coverage

    c = output_error_coverage(20)
    assert c["estimates"] >= 150
    assert 0.80 <= c["corrected"] <= 0.99, c
    assert c["conventional"] < c["corrected"]


def test_output_error_agrees_with_the_textbook_within_a_third_of_its_sigma(c172):
    """The issue's estimator-to-estimator check, in the default run: the elevator 3-2-1-1 of the c172
    multistep as the world recorded it (seed 31, 1-13 s, every output and input noisy), longitudinal
    parameters, alpha/q/theta/V/a_x/a_z fitted, the vane/gyro/accelerometer biases and the initial
    alpha, q, theta, V estimated by both. Measured: every common parameter within 0.13 of aerosim's
    corrected sigma (median 0.04). The reference at a 0.02-s step was 0.60 away (its own estimates
    moved by 0.65 sigma between 0.02 and 0.01 s: the inputs' noise integrated too coarsely), which is
    what the earlier sessions read as the two simulations' disagreement."""
    from aerosim.ident.output_error import AXIS_CHANNELS, Manoeuvre, identify_output_error
    from aerosim.world import fly

    vehicle, prior = c172
    flight = fly("multistep", seed=31, aircraft_dir=C172)
    data = flight.measured
    res = identify_output_error([Manoeuvre(data, 1.0, 13.0, "3211")], vehicle, prior, axes="longitudinal")
    fitted = tuple(c for c in AXIS_CHANNELS["longitudinal"] if c in res.channels)
    assert set(fitted) == set(res.channels) and len(res.names) >= 10
    ref = TextbookOutputError(data.frame, vehicle, prior, res.names, 1.0, 13.0, fitted=fitted,
                              initial=("alpha_rad", "q_rad_s", "theta_rad", "tas_m_s")).fit()
    gap = np.abs(res.estimate - ref.estimate) / res.std_corrected
    assert np.max(gap) < 0.3, dict(zip(res.names, np.round(gap, 2)))
    truth = ParameterSet.from_dict(flight.truth["parameters"])
    t = np.array([truth.value(n) for n in res.names])
    for est in (res.estimate, ref.estimate):
        assert np.mean(np.abs(est - t) / res.std_corrected < 2.0) >= 0.8


@pytest.mark.slow
def test_the_reference_is_converged_in_its_step(c172):
    """The textbook's estimates on the noisy 3-2-1-1 do not move between its 0.01-s default step and
    0.005 s (measured: 0.00 of aerosim's corrected sigma; 0.02 s against 0.01 s: 0.65)."""
    from aerosim.ident.output_error import AXIS_CHANNELS, Manoeuvre, identify_output_error
    from aerosim.world import fly

    vehicle, prior = c172
    data = fly("multistep", seed=31, aircraft_dir=C172).measured
    res = identify_output_error([Manoeuvre(data, 1.0, 13.0, "3211")], vehicle, prior, axes="longitudinal")
    fitted = tuple(c for c in AXIS_CHANNELS["longitudinal"] if c in res.channels)
    fits = [TextbookOutputError(data.frame, vehicle, prior, res.names, 1.0, 13.0, fitted=fitted, dt=dt,
                                initial=("alpha_rad", "q_rad_s", "theta_rad", "tas_m_s")).fit() for dt in (0.01, 0.005)]
    assert np.max(np.abs(fits[0].estimate - fits[1].estimate) / res.std_corrected) < 0.05

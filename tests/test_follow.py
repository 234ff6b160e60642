"""A one-axis fit drives the axis it does not fit by that axis's measured states.

The follower (``generate(..., follow=...)``) adds tracking loads to the aircraft file; the tests
fly the c172 multistep's aileron and rudder inputs (13-45 s, seed 31) open loop on the prior
model, whose lateral gains differ from the world's truth by a 1-sigma draw, and compare the
flown lateral states with the measured ones with the follower on and off.
"""

from __future__ import annotations

import numpy as np
import pytest

from aerosim import ParameterSet
from aerosim.errors import AerosimError, JSBSimError
from aerosim.ident.output_error import followed_states, window_inputs
from aerosim.jsbsim.build import write_aircraft
from aerosim.jsbsim.simulator import Simulator
from aerosim.jsbsim.xmlwriter import follow_switch_prop, generate
from aerosim.replay import check_flight, initial_state
from aerosim.vehicle import Vehicle

from conftest import ROOT

C172 = ROOT / "aircraft" / "c172"
A, B = 13.0, 45.0


@pytest.fixture(scope="module")
def lateral_record():
    from aerosim.world import fly

    vehicle = Vehicle.load(C172)
    prior = ParameterSet.load(C172 / "params" / "preflight.json")
    part = check_flight(fly("multistep", seed=31, aircraft_dir=C172).measured, vehicle, A, B)
    return vehicle, prior, part


def _fly(vehicle, prior, part, tmp, follow, on):
    built = write_aircraft(vehicle, prior, "tabulated", tmp, follow=follow)
    sim = Simulator(built.path, vehicle, dt=1.0 / 120.0, check_load=False)     # the output error's step
    for axis in follow:
        sim.fdm[follow_switch_prop(axis)] = 1.0 if on else 0.0
    surfaces, loads = window_inputs(part, vehicle, A)
    driven = followed_states(part, vehicle, A, follow[0]) if follow else None
    t = part["time_s"].to_numpy() - A
    frame = sim.run(initial_state(part, A, vehicle, None), B - A, surfaces, external=loads, properties=driven,
                    record_times=t).data.frame
    return {c: np.interp(t, frame["time_s"], frame[c]) for c in frame.columns}


def _rms(a, b):
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


def test_the_lateral_axis_follows_its_measured_states(lateral_record, tmp_path):
    vehicle, prior, part = lateral_record
    free = _fly(vehicle, prior, part, tmp_path / "free", ("lateral",), on=False)
    driven = _fly(vehicle, prior, part, tmp_path / "driven", ("lateral",), on=True)
    plain = _fly(vehicle, prior, part, tmp_path / "plain", (), on=False)
    # switched off, the follower is not there
    for c in ("phi_rad", "alpha_rad", "q_rad_s"):
        assert _rms(free[c], plain[c]) < 1e-9, c
    x = part["tas_m_s"].to_numpy()
    # measured (rms of flown - measured, free -> driven): phi 0.025 -> 0.0039 rad, p 0.026 -> 0.0090,
    # r 0.029 -> 0.0105 rad/s, beta 0.012 -> 0.0043 rad (the rest: the sensors' noise, and the
    # loads the model lacks during the doublets, which a 6 rad/s follower leaves)
    for c, tol, ratio in (("phi_rad", 0.006, 0.25), ("p_rad_s", 0.012, 0.5), ("r_rad_s", 0.013, 0.5),
                          ("beta_rad", 0.006, 0.5)):
        measured = part[c].to_numpy()
        err_free, err_driven = _rms(free[c], measured), _rms(driven[c], measured)
        assert err_driven < tol and err_driven < ratio * err_free, (c, err_free, err_driven)
    assert np.std(part["phi_rad"]) > 0.05 and x.min() > 30.0      # the record does roll


def test_the_longitudinal_axis_follows_its_measured_states(lateral_record, tmp_path):
    vehicle, prior, part = lateral_record
    free = _fly(vehicle, prior, part, tmp_path / "free", ("longitudinal",), on=False)
    driven = _fly(vehicle, prior, part, tmp_path / "driven", ("longitudinal",), on=True)
    # measured: theta 0.14 -> 0.0035 rad, q 0.024 -> 0.0044 rad/s, V 18 -> 0.31 m/s; alpha 0.0057
    # -> 0.0086 rad, as the vane reads it (its bias, which the lateral fit does not see, against the
    # flight path that theta and V hold)
    for c, tol, ratio in (("theta_rad", 0.005, 0.05), ("q_rad_s", 0.007, 0.3), ("tas_m_s", 0.5, 0.05),
                          ("alpha_rad", 0.012, 2.0)):
        measured = part[c].to_numpy()
        err_free, err_driven = _rms(free[c], measured), _rms(driven[c], measured)
        assert err_driven < tol and err_driven < ratio * err_free, (c, err_free, err_driven)


def test_a_follower_is_asked_for_by_name_and_its_properties_checked(lateral_record, tmp_path):
    vehicle, prior, part = lateral_record
    with pytest.raises(AerosimError, match="unknown axis 'yaw'"):
        generate(vehicle, prior, "tabulated", follow=("yaw",))
    built = write_aircraft(vehicle, prior, "tabulated", tmp_path)
    sim = Simulator(built.path, vehicle, check_load=False)
    surfaces, loads = window_inputs(part, vehicle, A)
    with pytest.raises(JSBSimError, match="no property 'aerosim/follow/phi-rad'"):
        sim.run(initial_state(part, A, vehicle, None), 1.0, surfaces, external=loads,
                properties=followed_states(part, vehicle, A, "lateral"))


@pytest.mark.slow
def test_a_longitudinal_fit_over_lateral_manoeuvres_is_better_driven_than_flown_free():
    """The c172 multistep from the 3-2-1-1 through the aileron and rudder doublets (1-45 s), the
    longitudinal parameters estimated: with the lateral axis driven by its measured states the
    replay fits q and theta better and the estimates sit nearer the truth than with the lateral
    axis flown free on the prior. Measured: TIC theta 0.065 -> 0.026, q 0.039 -> 0.021; largest
    |estimate - truth| 3.8 -> 2.5 corrected sigma, within 2 sigma 8 -> 9 of 12."""
    from aerosim.ident.output_error import Manoeuvre, identify_output_error
    from aerosim.world import fly

    vehicle = Vehicle.load(C172)
    prior = ParameterSet.load(C172 / "params" / "preflight.json")
    flight = fly("multistep", seed=31, aircraft_dir=C172)
    truth = ParameterSet.from_dict(flight.truth["parameters"])
    m = [Manoeuvre(flight.measured, 1.0, 45.0, "1-45 s")]
    free = identify_output_error(m, vehicle, prior, axes="longitudinal", drive_other_axis=False)
    driven = identify_output_error(m, vehicle, prior, axes="longitudinal")
    assert free.followed is None and driven.followed == "lateral"
    assert driven.names == free.names and "beta_rad" not in driven.channels
    for c, ratio in (("theta_rad", 0.6), ("q_rad_s", 0.7)):
        assert driven.tic[c] < ratio * free.tic[c], (c, free.tic[c], driven.tic[c])
    t = np.array([truth.value(n) for n in driven.names])
    z_free, z_driven = (np.abs(r.estimate - t) / r.std_corrected for r in (free, driven))
    assert z_driven.max() < z_free.max() and np.sum(z_driven < 2) >= np.sum(z_free < 2)

"""The evidence of what no hypothesis explains (aerosim.gap.unexplained), on records built here
from closed-form motions (not by the world or the replay): consistent data with the stated noise
give nothing; a clipped gyro, and an oscillation beyond the rigid-body band, are found where they
are, against the sensor noise of the vehicle."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aerosim.flightdata import FlightData
from aerosim.gap.unexplained import (HIGH_FREQUENCY_HZ, KINEMATIC_RATIO, SPECTRAL_RATIO, evidence,
                                     high_frequency_excess, kinematic_inconsistency)

SIGMA_ANGLE, SIGMA_RATE = 0.0009, 0.0012      # FTB1's vehicle.toml (the test reads them back)


def _pitching_record(seed=0, bias=0.0, clip=None) -> FlightData:
    """100 Hz, 30 s: theta = 0.2 sin(0.8 t) with phi = 0.3 constant, so that
    theta' = q cos(phi) - r sin(phi) holds with q = theta' cos(phi), r = -theta' sin(phi), and
    phi' = p + (q sin(phi) + r cos(phi)) tan(theta) = 0 with p = 0; sensor noise added."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 30.0 + 1e-9, 0.01)
    theta = 0.2 * np.sin(0.8 * t)
    thetadot = 0.16 * np.cos(0.8 * t)
    phi = np.full(t.size, 0.3)
    q, r = thetadot * np.cos(phi), -thetadot * np.sin(phi)
    p = np.zeros(t.size)
    noisy = lambda x, s: x + rng.normal(0.0, s, t.size)  # noqa: E731
    gyro = {"p_rad_s": noisy(p, SIGMA_RATE), "q_rad_s": noisy(q, SIGMA_RATE) + bias, "r_rad_s": noisy(r, SIGMA_RATE)}
    if clip is not None:
        gyro["q_rad_s"] = np.clip(gyro["q_rad_s"], -clip, clip)
    return FlightData(pd.DataFrame({"time_s": t, **gyro, "phi_rad": noisy(phi, SIGMA_ANGLE),
                                    "theta_rad": noisy(theta, SIGMA_ANGLE)}), {})


def test_the_noise_figures_are_ftb1s(vehicle):
    noise = {c: max(s.noise.get(c, 0.0) for s in vehicle.sensors) for c in ("theta_rad", "q_rad_s")}
    assert noise == {"theta_rad": SIGMA_ANGLE, "q_rad_s": SIGMA_RATE}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_consistent_gyros_and_attitude_give_nothing_even_with_a_gyro_bias(vehicle, seed):
    """A constant gyro bias is a straight line in the kinematic residual, which the check removes."""
    assert kinematic_inconsistency(_pitching_record(seed), vehicle, 2.0, 28.0) == []
    assert kinematic_inconsistency(_pitching_record(seed, bias=0.004), vehicle, 2.0, 28.0) == []


def test_a_clipped_gyro_is_found_in_the_windows_where_it_clips(vehicle):
    """q clipped at 0.12 rad/s (its peaks are 0.16 cos(0.3) = 0.153): theta disagrees with the
    integrated rates in the windows holding a peak, by far more than the attitude noise."""
    f = _pitching_record(clip=0.12)
    found = kinematic_inconsistency(f, vehicle, 2.0, 28.0)
    assert found and all(u["channel"] == "theta_rad" and u["ratio"] > KINEMATIC_RATIO for u in found)
    peaks = np.arange(0, 40) * np.pi / 0.8           # where |theta'| peaks
    for u in found:
        a, b = u["time_s"]
        assert np.any((peaks > a - 0.6) & (peaks < b + 0.6)), u["time_s"]
    assert max(u["ratio"] for u in found) > 5.0


def _residuals(seed=0, amplitude=0.0, freq=6.0) -> pd.DataFrame:
    """Replay-residual rows as :func:`aerosim.gap.where.replay_residuals` gives them: 20 Hz, 4-s
    windows, q white at its sensor's 1 sigma, plus a sinusoid."""
    rng = np.random.default_rng(seed)
    rows = []
    for w in range(7):
        t = 17.0 + 4.0 * w + np.arange(0.0, 4.0 + 1e-9, 0.05)
        x = rng.normal(0.0, SIGMA_RATE, t.size) + amplitude * SIGMA_RATE * np.sin(2 * np.pi * freq * t)
        rows.append(pd.DataFrame({"time_s": t, "window": w, "channel": "q_rad_s", "residual": x}))
    return pd.concat(rows, ignore_index=True)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_white_residuals_at_the_sensor_noise_give_nothing(vehicle, seed):
    assert high_frequency_excess(_residuals(seed), vehicle) == []


def test_an_oscillation_beyond_the_rigid_body_band_is_found_at_its_frequency(vehicle):
    """A 6-Hz sinusoid of 2 sigma amplitude (power 2 sigma^2 against the noise's sigma^2 over the band
    above 3 Hz) is found, peaking within one bin (20 Hz / 32 = 0.625 Hz) of 6 Hz; the same at 1 Hz,
    inside the rigid-body band, is not looked at."""
    found = high_frequency_excess(_residuals(amplitude=2.0), vehicle)
    assert len(found) == 1 and found[0]["channel"] == "q_rad_s" and found[0]["ratio"] > SPECTRAL_RATIO
    assert abs(found[0]["peak_hz"] - 6.0) <= 0.625
    assert high_frequency_excess(_residuals(amplitude=2.0, freq=1.0), vehicle) == []
    assert HIGH_FREQUENCY_HZ > 1.0


def test_evidence_orders_both_checks_by_strength(vehicle):
    found = evidence(_pitching_record(clip=0.12), vehicle, _residuals(amplitude=3.0), 2.0, 28.0)
    assert {u["check"] for u in found} == {"kinematics", "spectrum"}
    assert [u["ratio"] for u in found] == sorted((u["ratio"] for u in found), reverse=True)


def test_the_residual_map_has_one_colour_scale_of_at_least_three_sigma():
    """A null's map (residuals within 1 sigma) is drawn on +-3 sigma, not stretched to its own
    largest value; a map with a 7-sigma bin is drawn on +-7 on every panel."""
    from aerosim.catalog import COEFFICIENTS
    from aerosim.gap.report import MAP_SIGMAS, map_colour_limit

    calm = pd.DataFrame({"mach": [0.8, 0.9], "alpha_deg": [5.0, 6.0], **{c: [0.2, -0.4] for c in COEFFICIENTS}})
    assert map_colour_limit(calm) == MAP_SIGMAS == 3.0
    rough = calm.copy()
    rough.loc[1, "Cm"] = -7.0
    assert map_colour_limit(rough) == 7.0


def test_the_spectra_figure_draws_a_flagged_channel_bold(vehicle, tmp_path):
    from aerosim.gap.report import plot_spectra
    from aerosim.report import save_figure

    class Diag:   # what plot_spectra reads of a Diagnosis
        replay_residuals = _residuals(amplitude=3.0)
        unexplained = high_frequency_excess(replay_residuals, vehicle)

    fig = plot_spectra(Diag(), vehicle)
    lines = {ln.get_label(): ln.get_linewidth() for ln in fig.axes[0].get_lines()}
    assert lines["q (beyond the noise)"] == 2.0
    assert save_figure(fig, tmp_path / "s.png").stat().st_size > 10_000

"""Open-loop replay driven by the measured surfaces, and its comparison with the flight."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from aerosim.errors import AerosimError
from aerosim.flightdata import FlightData
from aerosim.ident.postflight import identify_flight
from aerosim.replay import compare, replay, tic
from aerosim.world import fly, world_truth

from conftest import FTB1

KEY = ["alpha_rad", "q_rad_s", "theta_rad", "az_m_s2"]


@pytest.fixture(scope="module")
def seeded(seeded_dtft1):
    return seeded_dtft1


def test_replay_with_the_truth_and_perfect_sensors_reproduces_the_flight(vehicle, preflight):
    """Pins the alignment, the initial state and the surface mapping."""
    f = fly("dtft1", noise=False)
    run = replay(f.measured, vehicle, world_truth(FTB1), 17.0, 44.0, label="truth", mode="analytic")
    assert run.diverged == [] and run.steps == round(27 * 120)
    m = compare(f.measured, [run]).set_index("channel")
    assert m.loc["theta_rad", "rms"] < 1e-4
    assert m.loc["q_rad_s", "rms"] < 1e-4
    assert m.loc["alpha_rad", "rms"] < 3e-4
    assert m.loc["h_m", "max"] < 5.0
    assert m.loc["az_m_s2", "tic"] < 1e-3
    assert np.all(m["coverage"] == 1.0)


def test_identified_parameters_replay_dtft1_far_better_than_preflight(vehicle, preflight, seeded):
    ident = identify_flight(seeded.measured, vehicle, preflight)
    rec = ident.reconstruction.frame
    runs = [replay(seeded.measured, vehicle, p, 17.0, 44.0, window=5.0, label=lab, reconstruction=rec)
            for p, lab in ((preflight, "preflight"), (ident.params, "identified"))]
    t = compare(seeded.measured, runs).pivot(index="channel", columns="params", values="tic")
    assert np.all(t.loc[KEY, "identified"] < 0.1), t.loc[KEY]
    assert (t.loc["alpha_rad", "preflight"] >= 3 * t.loc["alpha_rad", "identified"]
            or t.loc["q_rad_s", "preflight"] >= 3 * t.loc["q_rad_s", "identified"])


def test_a_diverging_replay_reports_when_it_left_the_envelope(vehicle, preflight, seeded):
    """A parameter set more unstable in pitch than the vehicle (subsonic C_m,alpha 3 times the
    preflight's) departs in a 27-s open-loop replay, to alpha 66 deg with body rates that stay
    below the divergence limit: the angle bound catches it, the report says when, nothing is
    invented past it. (1.5 times, alpha reaches 15 deg and the replay is not stopped.)"""
    unstable = preflight.copy()
    unstable.set("Cm.F_uw.F0", 3.0 * preflight.value("Cm.F_uw.F0"))
    run = replay(seeded.measured, vehicle, unstable, 17.0, 44.0, label="unstable")
    assert len(run.diverged) == 1
    d = run.diverged[0]
    assert 17.0 < d["left_envelope_s"] < 44.0 and "diverged at t =" in d["message"]
    assert "angle of attack or sideslip beyond 40 deg" in d["message"]
    last = run.frame["alpha_rad"].dropna()
    assert np.degrees(np.abs(last).max()) <= 41.0
    assert np.isnan(run.frame["alpha_rad"].iloc[-1])       # nothing invented past the divergence
    m = compare(seeded.measured, [run]).set_index("channel")
    assert m.loc["alpha_rad", "coverage"] < 1.0


def test_missing_channels_and_gaps_are_named(vehicle, preflight, seeded):
    f = seeded.measured.frame
    with pytest.raises(AerosimError, match="needs channel.*beta_rad.*rudder_rad"):
        replay(FlightData(f.drop(columns=["beta_rad", "rudder_rad"])), vehicle, preflight, 17, 20)
    gap = f[(f["time_s"] < 18.0) | (f["time_s"] > 18.2)]
    with pytest.raises(AerosimError, match=r"time gap of 0\.2.* at t = 17\.99"):
        replay(FlightData(gap), vehicle, preflight, 17, 20)
    with pytest.raises(AerosimError, match="not inside the flight"):
        replay(seeded.measured, vehicle, preflight, 50, 70)


def test_tic_bounds():
    x = np.linspace(0, 1, 100)
    assert tic(x, x) == 0.0
    assert tic(-x, x) == pytest.approx(1.0)


def test_replay_cli(tmp_path, seeded):
    from aerosim.cli import main

    seeded.write(tmp_path / "flight")
    out = tmp_path / "rp"
    assert main(["replay", str(tmp_path / "flight"), "--params", str(FTB1 / "params" / "preflight.json"),
                 "--start", "17", "--end", "30", "--window", "4", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert set(s["metrics"]["preflight"]) >= {"alpha_rad", "q_rad_s", "theta_rad", "az_m_s2"}
    assert (out / "replay.png").is_file() and (out / "residuals.png").is_file()
    metrics = pd.read_csv(out / "metrics.csv")
    assert {"rms", "max", "bias", "correlation", "tic"} <= set(metrics.columns)
    assert metrics["window_start_s"].dropna().nunique() == 4


def test_the_fast_cross_product_is_numpys_bit_for_bit():
    """aerosim.vectors.cross (used by the filters' and replays' per-sample loops) against np.cross:
    (N, 3) x (N, 3), (3,) x (N, 3), (N, 3) x (3,), with random values, the same bits."""
    from aerosim.vectors import cross

    rng = np.random.default_rng(0)
    a, b, c = rng.normal(size=(50, 3)), rng.normal(size=(50, 3)), rng.normal(size=3)
    for x, y in ((a, b), (c, b), (a, c), (c, c)):
        assert np.array_equal(cross(x, y), np.cross(x, y))


def test_the_initial_heading_between_two_samples_through_north_is_the_flights(vehicle):
    """A heading recorded in [0, 2 pi) jumps through north: between those two samples the initial
    state's heading is the flight's (the clean truth's), not the average of 0 and 2 pi."""
    from aerosim.replay import check_flight, initial_state

    f = fly("dtft1", noise=False, hardships=["heading_wrap"])
    m = f.measured.frame
    t, psi = m["time_s"].to_numpy(), m["psi_rad"].to_numpy()
    jumps = np.flatnonzero(np.abs(np.diff(psi)) > np.pi)
    assert jumps.size, "the heading did not cross north"
    t0 = 0.5 * (t[jumps[0]] + t[jumps[0] + 1])
    part = check_flight(f.measured, vehicle, float(t[0]), float(t[-1]))
    got = initial_state(part, t0, vehicle, None)["psi_rad"]
    clean = float(np.interp(t0, f.clean["time_s"], np.unwrap(f.clean["psi_rad"])))
    assert abs((got - clean + np.pi) % (2 * np.pi) - np.pi) < 1e-3   # (linear between 100-Hz samples in the dive)

"""Bring your own aircraft: the c172 example from its raw log through import, compatibility check,
output-error and two-step identification and replay, with the synthetic world's truth (what
issue 9's tests ask for: injected errors recovered within their bounds; output error and the
two-step method agreeing within theirs)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aerosim.cli import main
from aerosim.params import ParameterSet
from aerosim.vehicle import Vehicle
from aerosim.world import fly
from aerosim.world import world_truth as truth_of

ROOT = Path(__file__).resolve().parents[1]
C172 = ROOT / "aircraft" / "c172"


@pytest.fixture(scope="module")
def chain(tmp_path_factory):
    """import -> check -> identify (output error, two-step) -> replay, through the CLI, once."""
    out = tmp_path_factory.mktemp("byo")
    ac = ["--aircraft", str(C172)]
    steps = [
        ["import", str(C172 / "logs" / "flight_log.csv"), "--map", str(C172 / "logs" / "channel_map.toml"),
         "--for", "check", "--for", "output-error", *ac, "--out", str(out / "flight")],
        ["check", str(out / "flight"), *ac, "--out", str(out / "check")],
        ["identify", "flight", str(out / "check"), *ac, "--method", "output-error", "--out", str(out / "oe")],
        ["identify", "flight", str(out / "check"), *ac, "--out", str(out / "two")],
        ["replay", str(out / "check"), *ac, "--params", str(out / "oe" / "params.json"), "--out", str(out / "replay")],
    ]
    for args in steps:
        assert main(args) == 0, args
    return out


@pytest.fixture(scope="module")
def world_truth():
    """What only the world knows about the shipped log (logs/build_log.py: seed 3, air_data effect)."""
    f = fly("multistep", effects=["air_data"], seed=3, aircraft_dir=C172)
    return f, truth_of(C172)


def test_shipped_files_match_their_scripts(world_truth):
    sys.path.insert(0, str(C172 / "params"))
    sys.path.insert(0, str(C172 / "logs"))
    try:
        import build_log
        import build_prior
    finally:
        sys.path[:2] = []
    assert build_prior.build().to_dict() == ParameterSet.load(C172 / "params" / "prior.json").to_dict()
    shipped = pd.read_csv(C172 / "logs" / "flight_log.csv")
    rebuilt = pd.read_csv(pd.io.common.StringIO(build_log.build().to_csv(index=False, float_format="%.7g")))
    pd.testing.assert_frame_equal(shipped, rebuilt)


def test_vehicle_is_conventional_powered_and_subsonic():
    v = Vehicle.load(C172)
    assert v.subsonic_only and v.thrust is not None
    assert {s.name for s in v.surfaces} == {"elevator", "aileron_left", "aileron_right", "rudder"}
    loads = v.thrust_loads(np.array([1000.0]))
    assert loads["fx_n"][0] == pytest.approx(1000.0)
    # thrust line 0.15 m below the CG: thrust pitches the nose up (body axes, y right)
    assert loads["my_nm"][0] == pytest.approx(150.0)


def test_compatibility_recovers_injected_biases_and_delay(chain, world_truth):
    flight, _ = world_truth
    e, b = flight.truth["effects"]["air_data"], flight.truth["sensor_biases"]
    injected = {"b_p": b["gyro_rad_s"][0], "b_q": b["gyro_rad_s"][1], "b_r": b["gyro_rad_s"][2],
                "b_ax": b["accel_m_s2"][0], "b_ay": b["accel_m_s2"][1], "b_az": b["accel_m_s2"][2],
                "b_alpha": np.radians(e["alpha_bias_deg"]) + b["vane_rad"][0], "k_alpha": e["alpha_scale"] - 1.0,
                "b_beta": np.radians(e["beta_bias_deg"]) + b["vane_rad"][1], "k_beta": e["beta_scale"] - 1.0,
                "tau_air": e["delay_s"], "b_tas": 0.0, "k_tas": 0.0, "w_n": 0.0, "w_e": 0.0}
    est = json.loads((chain / "check" / "summary.json").read_text())["estimates"]
    z = {k: (est[k]["estimate"] - v) / est[k]["std_corrected"] for k, v in injected.items()}
    assert max(abs(x) for x in z.values()) < 3.0, z
    assert est["tau_air"]["estimate"] == pytest.approx(0.06, abs=0.004)
    # and the conventional bounds alone are too optimistic for the integrated IMU biases
    assert est["b_p"]["std_conventional"] < 0.2 * est["b_p"]["std_corrected"]


def test_output_error_recovers_the_truth_within_its_bounds(chain, world_truth):
    _, truth = world_truth
    table = pd.read_csv(chain / "oe" / "table.csv")
    ident = table[table.identified]
    assert len(ident) >= 15
    z = (ident.estimate - [truth.value(n) for n in ident.parameter]) / ident.std_corrected
    # measured: 21 of 25 within 3 corrected sigma, the worst at 4.6 (the corrected bounds are still
    # optimistic by about 1.5 on data the compatibility check corrected); the conventional ones more so
    assert np.mean(np.abs(z) < 3.0) >= 0.8, dict(zip(ident.parameter, z.round(2)))
    assert np.all(np.abs(z) < 6.0), dict(zip(ident.parameter, z.round(2)))
    z_conv = (ident.estimate - [truth.value(n) for n in ident.parameter]) / ident.std_conventional
    assert np.mean(np.abs(z_conv) < 3.0) < np.mean(np.abs(z) < 3.0)
    summary = json.loads((chain / "oe" / "summary.json").read_text())
    assert summary["tic"]["q_rad_s"] < 0.05 and summary["tic"]["p_rad_s"] < 0.05


def test_output_error_and_two_step_agree(chain):
    """The parameters both methods identify agree: median within 1.5, all within 3.5 combined
    corrected sigma. Measured: median 0.98, the worst C_mq at 3.25, where the two-step estimate is
    2.9 of its own sigma from the truth and output error 1.6 (the two-step low-passes its inputs at
    5 Hz, which output error no longer does)."""
    oe = pd.read_csv(chain / "oe" / "table.csv").set_index("parameter")
    two = pd.read_csv(chain / "two" / "table.csv").set_index("parameter")
    common = [n for n in two.index if n in oe.index]
    assert len(common) >= 10
    z = np.array([(oe.loc[n, "estimate"] - two.loc[n, "estimate"])
                  / np.hypot(oe.loc[n, "std_corrected"], two.loc[n, "std_corrected"]) for n in common])
    assert np.median(np.abs(z)) < 1.5 and np.all(np.abs(z) < 3.5), dict(zip(common, z.round(2)))


def test_replay_with_the_identified_set_matches_the_flight(chain):
    s = json.loads((chain / "replay" / "summary.json").read_text())
    text = json.dumps(s)
    assert "tic" in text
    metrics = pd.read_csv(chain / "replay" / "metrics.csv")
    ours = metrics[metrics["params"] == metrics["params"].iloc[0]].set_index("channel")["tic"]
    assert ours["q_rad_s"] < 0.1 and ours["p_rad_s"] < 0.1 and ours["alpha_rad"] < 0.15, ours.to_dict()


def test_output_error_cli_errors(tmp_path, chain):
    args = ["identify", "flight", str(chain / "check"), "--aircraft", str(C172), "--method", "output-error"]
    assert main(args + ["--estimate", "CL.F_uw.m", "--out", str(tmp_path / "a")]) == 2
    assert main(args + ["--segment", "5:banana", "--out", str(tmp_path / "b")]) == 2
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_replay_refuses_a_flight_beyond_the_models_mach_range(chain):
    import dataclasses

    from aerosim.errors import AerosimError
    from aerosim.flightdata import FlightData
    from aerosim.replay import check_flight

    v = dataclasses.replace(Vehicle.load(C172), max_mach=0.15)
    with pytest.raises(AerosimError, match=r"Mach 0.1\d+ at t = .* beyond the model's range for c172 "
                                           r"\(\[model\] max_mach = 0.15"):
        check_flight(FlightData.read(chain / "check" / "flight.csv"), v, 0.0, 60.0)


@pytest.mark.slow
def test_diagnosis_of_the_c172_log_finds_no_gap(chain):
    """The log carries sensor errors only, which the check removed: nothing left to explain."""
    out = chain / "diagnose"
    assert main(["diagnose", str(chain / "check"), "--aircraft", str(C172), "--params", str(chain / "oe" / "params.json"),
                 "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["top"] == "none" and s["accepted"] == [], s["ranking"][:3]


@pytest.mark.slow
def test_diagnosis_finds_an_effect_withheld_from_the_c172_model(tmp_path, chain):
    """A c172 flight with its CG 10 cm aft of the book's, replayed with the model identified on the
    clean log: the diagnosis must name the CG offset."""
    fl = tmp_path / "cg"
    assert main(["world", "fly", "--aircraft", str(C172), "--scenario", "multistep", "--seed", "8",
                 "--effect", "cg_offset", "--out", str(fl)]) == 0
    out = tmp_path / "diag"
    assert main(["diagnose", str(fl), "--aircraft", str(C172), "--params", str(chain / "oe" / "params.json"),
                 "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["top"] == "cg_offset", s["ranking"][:3]


@pytest.mark.slow  # 75-80 s: kept out of the default run's 10-minute budget
def test_output_error_over_two_manoeuvres_at_once(chain, world_truth, tmp_path):
    """The log's two halves fitted together (each with its own initial states and start)."""
    _, truth = world_truth
    out = tmp_path / "two"
    assert main(["identify", "flight", str(chain / "check"), "--aircraft", str(C172), "--method", "output-error",
                 "--segment", "0:30", "--segment", "30:60", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert [(m["start_s"], m["end_s"]) for m in s["manoeuvres"]] == [(0.0, 30.0), (30.0, 60.0)]
    table = pd.read_csv(out / "table.csv")
    ident = table[table.identified]
    z = (ident.estimate - [truth.value(n) for n in ident.parameter]) / ident.std_corrected
    assert len(ident) >= 15 and np.mean(np.abs(z) < 3.0) >= 0.8, dict(zip(ident.parameter, z.round(2)))


def test_output_error_reports_its_biases_and_initial_states(chain):
    s = json.loads((chain / "oe" / "summary.json").read_text())
    assert s["biases_estimated"] == [] and s["output_biases"] == {}     # a flight aerosim check corrected
    assert s["initial_state"] == "estimated" and s["initial_state_corrections"]
    first = s["initial_state_corrections"][0]
    assert {"window_start_s", "alpha_rad", "q_rad_s", "theta_rad", "mach"} <= set(first)
    md = (chain / "oe" / "table.md").read_text()
    assert "Outputs fitted: alpha_rad" in md and "Initial-state corrections" in md


def test_output_error_choices_on_a_record_without_lateral_excitation(tmp_path, chain):
    """The elevator 3-2-1-1 alone (before the aileron doublet): a longitudinal-only fit with q-dot
    as an output, the measured initial state, and the airspeed bias asked for by name."""
    out = tmp_path / "lon"
    args = ["identify", "flight", str(chain / "check"), "--aircraft", str(C172), "--method", "output-error",
            "--segment", "1:13", "--axes", "longitudinal", "--outputs", "alpha,q,theta,tas,az,qdot",
            "--initial-state", "fixed", "--biases", "alpha,q,az", "--out", str(out)]
    assert main(args) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["outputs_fitted"] == ["alpha_rad", "q_rad_s", "theta_rad", "tas_m_s", "az_m_s2", "qdot_rad_s2"]
    assert "Savitzky-Golay" in s["outputs_derived"]["qdot_rad_s2"]
    assert s["initial_state"].startswith("fixed") and s["initial_state_corrections"] == []
    assert s["biases_estimated"] == ["alpha_rad", "q_rad_s", "az_m_s2"]
    names = [r["parameter"] for r in s["table"]]
    assert names and all(n.split(".")[0] in ("CD", "CL", "Cm") for n in names)
    cm = {r["parameter"]: r for r in s["table"]}["Cm.F_uw.F0"]
    assert cm["identified"] and abs(cm["estimate"] - (-0.92)) < 0.1
    assert s["tic"]["q_rad_s"] < 0.2
    md = (out / "table.md").read_text()
    assert "qdot_rad_s2 = d/dt of q_rad_s" in md and "not estimated (--initial-state fixed)" in md
    bad = tmp_path / "bad"
    assert main(args[:-2] + ["--outputs", "alpha,banana", "--out", str(bad)]) == 2
    assert main(args[:-2] + ["--biases", "mach", "--out", str(bad)]) == 2
    assert not bad.exists()


def test_a_fit_replays_its_own_segment_as_well_as_its_residual_says(tmp_path, chain):
    """Output error on the raw log (vane, gyro and accelerometer biases estimated, initial state
    estimated), then ``aerosim replay`` with that parameter file: the corrections the fit wrote
    beside it are applied, and each channel's TIC is within 1.5x of the fit's own."""
    ac = ["--aircraft", str(C172)]
    oe = tmp_path / "oe"
    assert main(["identify", "flight", str(chain / "flight"), *ac, "--method", "output-error", "--segment", "1:13",
                 "--axes", "longitudinal", "--out", str(oe)]) == 0
    fit = json.loads((oe / "summary.json").read_text())
    assert {"alpha_rad", "q_rad_s", "az_m_s2"} <= set(fit["biases_estimated"])
    assert (oe / "corrections.json").is_file()
    rep = tmp_path / "replay"
    assert main(["replay", str(chain / "flight"), *ac, "--params", str(oe / "params.json"), "--start", "1",
                 "--end", "13", "--out", str(rep)]) == 0
    s = json.loads((rep / "summary.json").read_text())
    (label, applied), = s["corrections"].items()
    assert applied["initial_state_windows"] == 1 and applied["output_biases"]
    for c in ("alpha_rad", "q_rad_s", "theta_rad", "az_m_s2"):
        assert s["metrics"][label][c]["tic"] <= 1.5 * fit["tic"][c], (c, s["metrics"][label][c]["tic"], fit["tic"][c])
    plain = tmp_path / "plain"
    assert main(["replay", str(chain / "flight"), *ac, "--params", str(oe / "params.json"), "--start", "1",
                 "--end", "13", "--no-corrections", "--out", str(plain)]) == 0
    assert json.loads((plain / "summary.json").read_text())["corrections"] == {}

"""The aerosim command: outputs, summary.json, one-line errors with exit code 2."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from aerosim.cli import main

from conftest import FTB1


def test_model_command_writes_outputs(tmp_path):
    out = tmp_path / "out"
    assert main(["model", "--aircraft", str(FTB1), "--out", str(out), "--points", "61"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["command"] == "model" and summary["n_gains"] == 93
    assert 4.4 < summary["CL_alpha_per_rad_at_mach_0.3"] < 4.9
    assert (out / "characteristic_functions.png").stat().st_size > 10_000
    assert len((out / "gains.csv").read_text().splitlines()) == 62


def test_bad_params_file_gives_one_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "aerosim.parameters", "version": 1, "gains": {"CL.F_zz": {}}}')
    out = tmp_path / "out"
    assert main(["model", "--params", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown gain 'CL.F_zz'" in err and "bad.json" in err
    assert not out.exists() or not any(out.iterdir())


SCENARIO = FTB1 / "scenarios"


def test_xml_command_validates_and_reports(tmp_path):
    out = tmp_path / "xml"
    assert main(["xml", "--mode", "tabulated", "--tol", "1e-3", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["mode"] == "tabulated" and s["passed"] is True
    assert s["max_table_error_rel"] <= 1e-3 and 0 < s["max_rel_coeff_error"] < 1e-2
    assert (out / "ftb1_tabulated.xml").is_file()
    assert main(["xml", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["mode"] == "analytic" and s["max_rel_coeff_error"] <= 1e-9


def test_simulate_command_runs_the_shipped_scenario(tmp_path):
    out = tmp_path / "sim"
    argv = ["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic", str(SCENARIO / "doublets_ic.toml"),
            "--t-end", "5", "--out", str(out)]
    assert main(argv) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["stop_reason"] == "end_time" and s["steps"] == 1000 and s["coupling"] == "xml"
    assert s["max_rel_coeff_error"] <= 1e-9
    sim = pd.read_csv(out / "simulation.csv")
    assert {"alpha_rad", "h_m", "CL", "ax_m_s2", "elevon_left_rad"} <= set(sim.columns)
    assert sim["time_s"].iloc[-1] == pytest.approx(5.0)
    assert (out / "time_histories.png").stat().st_size > 20_000


def test_simulate_takes_initial_state_from_a_flight_data_csv(tmp_path):
    # a previous run's output is a valid input: surfaces, and the first row as initial state
    first = tmp_path / "first"
    assert main(["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic",
                 str(SCENARIO / "doublets_ic.toml"), "--t-end", "2", "--out", str(first)]) == 0
    again = tmp_path / "again"
    assert main(["simulate", "--inputs", str(first / "simulation.csv"), "--out", str(again)]) == 0
    s = json.loads((again / "summary.json").read_text())
    assert s["rms_alpha_rad"] < 1e-6 and s["rms_h_m"] < 1e-2  # replaying itself


def test_simulate_rejects_unknown_columns_without_output(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,elevon_lft_rad\n0,0\n1,0\n")
    out = tmp_path / "out"
    assert main(["simulate", "--inputs", str(bad), "--ic", str(SCENARIO / "doublets_ic.toml"),
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "bad.csv" in err and "elevon_lft_rad" in err and len(err.strip().splitlines()) == 1
    assert not (out / "summary.json").exists()


def test_simulate_reports_a_bad_initial_condition_file(tmp_path, capsys):
    ic = tmp_path / "ic.toml"
    ic.write_text("h_m = 1000.0\nalfa_rad = 0.1\n")
    assert main(["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic", str(ic),
                 "--out", str(tmp_path / "o")]) == 2
    assert "'alfa_rad' is not an initial-condition channel" in capsys.readouterr().err

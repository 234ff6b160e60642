"""The aerosim command: outputs, summary.json, one-line errors with exit code 2."""

from __future__ import annotations

import json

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

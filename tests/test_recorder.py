"""A flight as a recorder without GPS writes it, through import, check, output error and replay
with one channel map and no hand step (issue 24's tests).

The recorder file is written here from a synthetic c172 multistep: whitespace-separated, no header,
angles in degrees, altitude-free (static pressure in hPa instead), airspeed in knots, Mach absent,
two thrust columns in lbf, no GPS, and the heading written in [0, 360) with every crossing of north
smeared over two samples as a recorder's filter smears it (359, 240, 120, 1). The world's clean
states are the reference for the repaired heading and the derived channels.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from aerosim.cli import main
from aerosim.flightdata import FlightData
from aerosim.ident.compatibility import CompatibilityResult, check_compatibility
from aerosim.vehicle import Vehicle
from aerosim.world import fly

ROOT = Path(__file__).resolve().parents[1]
C172 = ROOT / "aircraft" / "c172"
DEG, FT, KT, LBF = np.degrees(1.0), 0.3048, 0.514444, 4.4482216152605
OFFSET_DEG = 8.0        # the recorder's heading: the world's (0 to -15 deg) turned to cross north
COLUMNS = ["TIME", "AOA", "AOS", "P", "Q", "R", "NX", "NY", "NZ", "PHI", "THETA", "HDG", "KTAS", "PS", "DE",
           "DAL", "DAR", "DR", "THR_L", "THR_R"]
MAP = f"""
[file]
format = "whitespace"
header = false
columns = {json.dumps(COLUMNS)}

[time]
column = "TIME"
unit = "s"

[channels]
alpha_rad = {{ column = "AOA", unit = "deg" }}
beta_rad = {{ column = "AOS", unit = "deg" }}
p_rad_s = {{ column = "P", unit = "deg/s" }}
q_rad_s = {{ column = "Q", unit = "deg/s" }}
r_rad_s = {{ column = "R", unit = "deg/s" }}
ax_m_s2 = {{ column = "NX", unit = "g" }}
ay_m_s2 = {{ column = "NY", unit = "g" }}
az_m_s2 = {{ column = "NZ", unit = "g", scale = -1.0 }}
phi_rad = {{ column = "PHI", unit = "deg" }}
theta_rad = {{ column = "THETA", unit = "deg" }}
psi_rad = {{ column = "HDG", unit = "deg" }}
tas_m_s = {{ column = "KTAS", unit = "kt" }}
p_static_pa = {{ column = "PS", unit = "hPa" }}
elevator_rad = {{ column = "DE", unit = "deg" }}
aileron_left_rad = {{ column = "DAL", unit = "deg" }}
aileron_right_rad = {{ column = "DAR", unit = "deg" }}
rudder_rad = {{ column = "DR", unit = "deg" }}
thrust_n = {{ expr = "THR_L + THR_R", unit = "lbf" }}

[derived]
h_m = "static_pressure"
mach = "tas"
"""


def _smeared_heading(psi_rad: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """Heading in [0, 360) deg, each wrap smeared over the two samples after it."""
    unwrapped = np.degrees(np.unwrap(psi_rad)) + OFFSET_DEG     # the turn to the left crosses north
    wrapped = unwrapped % 360.0
    crossings = list(np.flatnonzero(np.abs(np.diff(wrapped)) > 180.0))
    out = wrapped.copy()
    for k in crossings:
        if k + 3 < out.size and all(abs(c - k) > 3 for c in crossings if c != k):
            out[k + 1] = (2 * wrapped[k] + wrapped[k + 3]) / 3     # between 359 and 1: ~240
            out[k + 2] = (wrapped[k] + 2 * wrapped[k + 3]) / 3     # ~120
    return out, crossings


@pytest.fixture(scope="module")
def recorder(tmp_path_factory):
    """The recorder file and map, and the world's flight behind them."""
    flight = fly("multistep", effects=["air_data"], seed=7, aircraft_dir=C172)
    m = flight.measured.frame
    heading, crossings = _smeared_heading(m["psi_rad"].to_numpy())
    assert crossings                     # the test means something only if the heading crosses north
    assert np.any(np.abs(np.diff(heading)) > 90.0) and np.any((heading > 100) & (heading < 260))  # smeared
    thrust = m["thrust_n"].to_numpy() / LBF
    cols = [m["time_s"], m["alpha_rad"] * DEG, m["beta_rad"] * DEG, m["p_rad_s"] * DEG, m["q_rad_s"] * DEG,
            m["r_rad_s"] * DEG, m["ax_m_s2"] / 9.80665, m["ay_m_s2"] / 9.80665, -m["az_m_s2"] / 9.80665,
            m["phi_rad"] * DEG, m["theta_rad"] * DEG, heading, m["tas_m_s"] / KT,
            m["qbar_pa"] / (0.7 * m["mach"] ** 2) / 100.0, m["elevator_rad"] * DEG, m["aileron_left_rad"] * DEG,
            m["aileron_right_rad"] * DEG, m["rudder_rad"] * DEG, 0.52 * thrust, 0.48 * thrust]
    out = tmp_path_factory.mktemp("recorder")
    log = out / "REC001.DAT"
    np.savetxt(log, np.column_stack(cols), fmt="%12.6f")
    (out / "map.toml").write_text(MAP)
    return flight, log, out / "map.toml", out


@pytest.fixture(scope="module")
def chain(recorder):
    flight, log, cmap, out = recorder
    ac = ["--aircraft", str(C172)]
    steps = {
        "import": ["import", str(log), "--map", str(cmap), "--for", "check", "--for", "output-error", *ac,
                   "--out", str(out / "flight")],
        "check": ["check", str(out / "flight"), *ac, "--out", str(out / "check")],
        "oe": ["identify", "flight", str(out / "check"), *ac, "--method", "output-error", "--segment", "0:30",
               "--axes", "longitudinal", "--out", str(out / "oe")],
        "replay": ["replay", str(out / "check"), *ac, "--params", str(out / "oe" / "params.json"),
                   "--start", "0", "--end", "30", "--out", str(out / "replay")],
    }
    for name, args in steps.items():
        assert main(args) == 0, name
    return {k: json.loads((out / k / "summary.json").read_text()) for k in ("flight", "check", "oe", "replay")} | {
        "out": out}


def test_the_recorder_file_imports_with_one_map(recorder, chain):
    flight, log, _, out = recorder
    s = chain["flight"]
    imported = FlightData.read(out / "flight" / "flight.csv")
    clean = flight.clean
    t = imported.time_s
    truth = {c: np.interp(t, clean["time_s"], clean[c]) for c in ("psi_rad", "h_m", "mach", "thrust_n")}
    # every smeared wrap was found and repaired, and the heading is the world's within the sensor noise
    _, crossings = _smeared_heading(flight.measured.frame["psi_rad"].to_numpy())
    spans = [(r["first_row"] - 2, r["first_row"] - 2 + max(r["samples"], 1)) for r in s["repairs"]]
    assert all(any(a - 1 <= k <= b for a, b in spans) for k in crossings)      # every wrap repaired
    assert sum(r["samples"] for r in s["repairs"]) > 0
    noise = {"psi_rad": 0.0009, "h_m": 3.0, "mach": 0.001, "thrust_n": 25.0}
    psi = imported["psi_rad"] - np.radians(OFFSET_DEG)
    err = np.angle(np.exp(1j * (psi - truth["psi_rad"])))
    assert np.max(np.abs(err)) < 5 * noise["psi_rad"], np.max(np.abs(err))
    # the derived channels (pressure altitude, Mach from TAS and ISA) and the summed thrust, likewise
    assert set(s["derived"]) == {"h_m", "mach"}
    for c in ("h_m", "mach", "thrust_n"):
        rms = float(np.sqrt(np.mean((imported[c] - truth[c]) ** 2)))
        assert rms < 2.0 * noise[c], (c, rms)


def test_check_without_gps_holds_the_wind_and_recovers_the_biases(recorder, chain):
    flight, _, _, _ = recorder
    est = chain["check"]["estimates"]
    for w in ("w_n", "w_e"):
        assert est[w]["status"].startswith("held: no GPS") and est[w]["estimate"] == 0.0 and not est[w]["applied"]
    e, b = flight.truth["effects"]["air_data"], flight.truth["sensor_biases"]
    injected = {"b_p": b["gyro_rad_s"][0], "b_q": b["gyro_rad_s"][1], "b_r": b["gyro_rad_s"][2],
                "b_ax": b["accel_m_s2"][0], "b_az": b["accel_m_s2"][2],
                "b_alpha": np.radians(e["alpha_bias_deg"]) + b["vane_rad"][0], "k_alpha": e["alpha_scale"] - 1.0,
                "b_beta": np.radians(e["beta_bias_deg"]) + b["vane_rad"][1], "k_beta": e["beta_scale"] - 1.0,
                "tau_air": e["delay_s"]}
    z = {k: (est[k]["estimate"] - v) / est[k]["std_corrected"] for k, v in injected.items()}
    assert all(est[k]["applied"] for k in injected), {k: est[k]["status"] for k in injected}
    assert max(abs(x) for x in z.values()) < 2.0, z
    # the airspeed's own bias and scale cannot be told apart from a ground speed nobody measured
    for k in chain["check"]["not_applied"]:
        assert not est[k]["applied"] and (est[k]["status"].startswith(("held", "not determined", "implausible")))


def test_output_error_and_replay_run_on_the_corrected_recorder_flight(chain):
    oe, rp = chain["oe"], chain["replay"]
    assert oe["estimated"] > 0 and all(np.isfinite(v) for v in oe["tic"].values())
    tic = rp["metrics"]["oe"]
    assert tic["q_rad_s"]["tic"] < 0.3 and tic["alpha_rad"]["tic"] < 0.3, tic


def test_an_implausible_estimate_is_flagged_and_not_applied(recorder, chain):
    """k_alpha (true 0.06 here) declared plausible only within +-0.01: flagged, held, not applied."""
    flight, _, _, out = recorder
    imported = FlightData.read(out / "flight" / "flight.csv")
    vehicle = Vehicle.load(C172)
    res = check_compatibility(imported, vehicle, 0.0, 20.0, plausible={"k_alpha": (-0.01, 0.01)})
    row = res.table.set_index("parameter").loc["k_alpha"]
    assert row.status.startswith("implausible") and not row.applied
    assert "k_alpha" not in res.applied and "k_alpha" in set(res.flagged.parameter)
    corrected = res.corrected(imported)
    # the corrected alpha keeps the measured scale: only the bias and the delay came off
    t, a = imported.time_s, res.applied
    expected = np.interp(t + a["tau_air"], t, imported["alpha_rad"] - a["b_alpha"])
    assert np.allclose(corrected["alpha_rad"], expected, rtol=0, atol=1e-12)


def test_corrected_mach_follows_the_corrected_airspeed(recorder, chain):
    """An airspeed bias and scale factor come off Mach too: the speed of sound the air data imply is kept."""
    _, _, _, out = recorder
    imported = FlightData.read(out / "flight" / "flight.csv")
    table = pd.DataFrame({"parameter": ["b_tas", "k_tas", "tau_air"], "unit": ["m/s", "-", "s"],
                          "estimate": [3.0, 0.02, 0.013], "std_conventional": [0.1, 0.001, 0.001],
                          "std_corrected": [0.1, 0.001, 0.001], "status": ["estimated"] * 3,
                          "applied": [True] * 3})
    c = CompatibilityResult(table, {}, 0.0, 0, 0.0, 1.0).corrected(imported)
    t = imported.time_s
    shifted = {k: np.interp(t + 0.013, t, imported[k]) for k in ("tas_m_s", "mach")}
    assert np.allclose(c["tas_m_s"], (shifted["tas_m_s"] - 3.0) / 1.02, rtol=1e-12)
    assert np.allclose(c["tas_m_s"] / c["mach"], shifted["tas_m_s"] / shifted["mach"], rtol=1e-9)
    assert np.all(c["mach"] < shifted["mach"])


LONGITUDINAL_MAP = """
[time]
column = "t"
unit = "s"

[channels]
alpha_rad = { column = "aoa_deg", unit = "deg" }
q_rad_s = { column = "q_dps", unit = "deg/s" }
theta_rad = { column = "theta_deg", unit = "deg" }
ax_m_s2 = { column = "nx", unit = "g" }
az_m_s2 = { column = "nz", unit = "g", scale = -1.0 }
tas_m_s = { column = "vtas_kt", unit = "kt" }
elevator_rad = { column = "de_deg", unit = "deg" }
thrust_n = { column = "fn_lbf", unit = "lbf" }

[derived]
h_m = { from = "density", density_kg_m3 = %(rho)r }
mach = "tas"
"""


@pytest.fixture(scope="module")
def longitudinal(tmp_path_factory):
    """A business jet's kind of record: longitudinal only, no heading, no GPS, no Mach or altitude,
    the air density known from the test conditions."""
    from aerosim.airdata import standard_atmosphere

    flight = fly("longitudinal", seed=11, aircraft_dir=C172)
    m = flight.measured.frame
    out = tmp_path_factory.mktemp("longitudinal")
    pd.DataFrame({"t": m["time_s"], "aoa_deg": m["alpha_rad"] * DEG, "q_dps": m["q_rad_s"] * DEG,
                  "theta_deg": m["theta_rad"] * DEG, "nx": m["ax_m_s2"] / 9.80665, "nz": -m["az_m_s2"] / 9.80665,
                  "vtas_kt": m["tas_m_s"] / KT, "de_deg": m["elevator_rad"] * DEG,
                  "fn_lbf": m["thrust_n"] / LBF}).to_csv(out / "log.csv", index=False, float_format="%.7g")
    rho = float(standard_atmosphere().density(1500.0))           # the test condition: 1500 m
    (out / "map.toml").write_text(LONGITUDINAL_MAP % {"rho": rho})
    return flight, out


@pytest.mark.slow  # 75-80 s: kept out of the default run's 10-minute budget
def test_a_longitudinal_record_needs_no_heading_lateral_channels_or_gps(longitudinal):
    flight, out = longitudinal
    ac = ["--aircraft", str(C172)]
    assert main(["import", str(out / "log.csv"), "--map", str(out / "map.toml"), "--for", "check", "--for",
                 "output-error", "--for", "replay", *ac, "--out", str(out / "flight")]) == 0
    assert main(["check", str(out / "flight"), *ac, "--end", "20", "--out", str(out / "check")]) == 0
    chk = json.loads((out / "check" / "summary.json").read_text())
    assert any("longitudinal record" in a for a in chk["assumed"]) and any("no psi_rad" in a for a in chk["assumed"])
    for k in ("b_p", "b_r", "b_ay", "b_beta", "k_beta", "w_n", "w_e"):
        assert chk["estimates"][k]["status"].startswith("held") and not chk["estimates"][k]["applied"]
    assert main(["identify", "flight", str(out / "check"), *ac, "--method", "output-error", "--segment", "0:20",
                 "--out", str(out / "oe")]) == 0
    oe = json.loads((out / "oe" / "summary.json").read_text())
    assert set(oe["outputs_fitted"]) <= {"alpha_rad", "q_rad_s", "theta_rad", "tas_m_s", "ax_m_s2", "az_m_s2"}
    assert all(r["parameter"].split(".")[0] in ("CD", "CL", "Cm") for r in oe["table"])
    assert main(["replay", str(out / "check"), *ac, "--params", str(out / "oe" / "params.json"), "--end", "20",
                 "--out", str(out / "replay")]) == 0
    metrics = json.loads((out / "replay" / "summary.json").read_text())["metrics"]["oe"]
    assert "beta_rad" not in metrics and "p_rad_s" not in metrics        # filled channels are not compared
    assert metrics["q_rad_s"]["tic"] < 0.1 and metrics["theta_rad"]["tic"] < 0.1, metrics
    # the two-step method needs the six degrees of freedom, and says which channels and how to get them
    assert main(["identify", "flight", str(out / "check"), *ac, "--out", str(out / "two")]) == 2


def test_a_smeared_heading_not_imported_is_refused_by_the_jobs(recorder, tmp_path):
    """The recorder's heading fed to check/replay as it is (no import): refused, naming the row."""
    flight, _, _, _ = recorder
    frame = flight.measured.frame.copy()
    frame["psi_rad"] = np.radians(_smeared_heading(frame["psi_rad"].to_numpy())[0])
    path = tmp_path / "flight.csv"
    FlightData(frame, {}).to_csv(path)
    for cmd in (["check", str(path)], ["replay", str(path), "--params", str(C172 / "params" / "preflight.json")]):
        assert main([*cmd, "--aircraft", str(C172), "--out", str(tmp_path / "out")]) == 2
        assert not (tmp_path / "out").exists()

"""Flight-log import through a channel map: units, validation errors naming file/column/rows,
nothing written on bad input, resampling and export (aerosim.dataimport)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aerosim.cli import main
from aerosim.dataimport import ChannelMap, export, import_flight, unit_factor
from aerosim.errors import AerosimError
from aerosim.flightdata import FlightData

ROOT = Path(__file__).resolve().parents[1]
C172 = ROOT / "aircraft" / "c172"

MAP = """
[time]
column = "T"
unit = "ms"

[channels]
alpha_rad = { column = "AOA", unit = "deg" }
q_rad_s = { column = "Q", unit = "deg/s" }
az_m_s2 = { column = "NZ", unit = "g", scale = -1.0 }
ax_m_s2 = { column = "NX", unit = "g" }
ay_m_s2 = { column = "NY", unit = "g" }
h_m = { column = "ALT", unit = "ft" }
tas_m_s = { column = "V", unit = "kt" }
p_static_pa = { column = "PS", unit = "hPa" }
"""


def _log(n: int = 200, rate: float = 50.0) -> pd.DataFrame:
    t = np.arange(n) / rate
    return pd.DataFrame({"T": t * 1000.0, "AOA": 5 + np.sin(t), "Q": 2 * np.cos(t), "NZ": 1 + 0.1 * np.sin(t),
                         "NX": 0.02 + 0 * t, "NY": 0 * t, "ALT": 10000 + 10 * t, "V": 150 + 0 * t, "PS": 700 + 0 * t})


def _write(tmp_path, frame: pd.DataFrame, text: str = MAP) -> tuple[Path, ChannelMap]:
    log = tmp_path / "log.csv"
    frame.to_csv(log, index=False)
    mp = tmp_path / "map.toml"
    mp.write_text(text)
    return log, ChannelMap.load(mp)


def test_units_are_converted_to_si(tmp_path):
    log, cmap = _write(tmp_path, _log())
    f = import_flight(log, cmap)
    r = f.row(0)
    assert r["time_s"] == 0.0 and f.time_s[1] == pytest.approx(0.02)
    assert r["alpha_rad"] == pytest.approx(math.radians(5.0))
    assert r["q_rad_s"] == pytest.approx(math.radians(2.0))
    assert r["az_m_s2"] == pytest.approx(-9.80665)          # 1 g of load factor up = -g along body z
    assert r["h_m"] == pytest.approx(3048.0)
    assert r["tas_m_s"] == pytest.approx(150 * 1852 / 3600)
    assert r["p_static_pa"] == pytest.approx(70000.0)


def test_unit_spellings_and_errors():
    assert unit_factor("kts", "m/s", "x") == pytest.approx(0.514444, rel=1e-5)
    assert unit_factor("psf", "Pa", "x") == pytest.approx(47.880259, rel=1e-6)
    with pytest.raises(AerosimError, match="map.toml: channels.h_m.unit: unit 'deg' cannot be converted"):
        unit_factor("deg", "m", "map.toml: channels.h_m.unit")
    with pytest.raises(AerosimError, match="unknown unit 'furlongs_per_blink'"):
        unit_factor("furlongs_per_blink", "m/s", "x")


@pytest.mark.parametrize("case, edit, message", [
    ("absent column", lambda f: f.drop(columns=["Q"]), r"column\(s\) not in .*log.csv: 'Q' \(for q_rad_s\)"),
    ("time goes back", lambda f: f.assign(T=f["T"].where(f.index != 50, f["T"][48])),
     r"log.csv: time column 'T' goes back at rows 51-52"),
    ("duplicate time", lambda f: f.assign(T=f["T"].where(f.index != 50, f["T"][49])),
     r"log.csv: time column 'T' repeats 0.98 s at rows 51-52"),
    ("NaN run", lambda f: f.assign(AOA=f["AOA"].where((f.index < 100) | (f.index > 140))),
     r"log.csv: column 'AOA' is missing \(NaN or empty\) at rows 102-142, 41 sample\(s\)"),
    ("rad holding degrees", lambda f: f, r"column 'AOA' \(-> alpha_rad, declared 'rad'\) reaches .* at rows 2-201.*"
                                         r"is the unit deg\?"),
    ("g read as m/s^2", lambda f: f, r"specific force has a median magnitude of .* is the unit 'g'\?"),
    ("not numeric", lambda f: f.astype({"V": object}).assign(V=lambda d: d["V"].where(d.index != 7, "12;5")),
     r"log.csv: column 'V' is not numeric at row 9 \('12;5'\)"),
])
def test_bad_input_names_file_column_rows_and_writes_nothing(tmp_path, case, edit, message):
    text = MAP
    if case == "rad holding degrees":
        text = MAP.replace('alpha_rad = { column = "AOA", unit = "deg" }', 'alpha_rad = { column = "AOA", unit = "rad" }')
    if case == "g read as m/s^2":
        text = (MAP.replace('unit = "g", scale = -1.0', 'unit = "m/s^2", scale = -1.0')
                .replace('column = "NX", unit = "g"', 'column = "NX", unit = "m/s^2"')
                .replace('column = "NY", unit = "g"', 'column = "NY", unit = "m/s^2"'))
    log, _ = _write(tmp_path, edit(_log()), text)
    out = tmp_path / "out"
    with pytest.raises(AerosimError, match=message):
        import_flight(log, ChannelMap.load(tmp_path / "map.toml"))
    assert main(["import", str(log), "--map", str(tmp_path / "map.toml"), "--out", str(out)]) == 2
    assert not out.exists()


def test_missing_channels_for_a_job_are_named(tmp_path):
    log, cmap = _write(tmp_path, _log())
    with pytest.raises(AerosimError, match=r"the job needs beta_rad, p_rad_s \(file"):
        import_flight(log, cmap, require=("alpha_rad", "beta_rad", "p_rad_s"))
    # a longitudinal record: replay needs no lateral channel; what it lacks comes with the option that gives it
    with pytest.raises(AerosimError, match=r"the job needs theta_rad, mach \(\[derived\] mach = \"tas\"") as e:
        import_flight(log, cmap, jobs=("replay",))
    assert "beta_rad" not in str(e.value) and "psi_rad" not in str(e.value)
    out = tmp_path / "out"
    assert main(["import", str(log), "--map", str(tmp_path / "map.toml"), "--for", "replay", "--out", str(out)]) == 2
    assert not out.exists()


def test_map_errors_name_the_field(tmp_path):
    for text, msg in ((MAP.replace('column = "T"\n', ""), r"\[time\] needs exactly one of column or rate_hz"),
                      (MAP + 'nonsense_rad_x = { column = "Q", unit = "rad" }\n',
                       r"channels.nonsense_rad_x: not a canonical channel"),
                      (MAP + 'flap_rad = { column = "Q", unit = "deg" }\n', None),
                      (MAP.replace('unit = "ft"', 'unit = "s"'), r"channels.h_m.unit: unit 's' cannot be converted"),
                      (MAP + "\n[extra]\n", r"unknown table\(s\) extra")):
        p = tmp_path / "m.toml"
        p.write_text(text)
        if msg is None:  # a surface-like name is accepted as a surface position channel
            ChannelMap.load(p)
            continue
        with pytest.raises(AerosimError, match=msg):
            ChannelMap.load(p)


def test_short_gaps_are_bridged_resampled_and_parquet_round_trips(tmp_path):
    frame = _log(rate=50.0)
    frame.loc[[30, 31], "AOA"] = np.nan        # 0.06 s: inside max_gap_s = 0.2
    log, _ = _write(tmp_path, frame, MAP + "\n[options]\nrate_hz = 100.0\n")
    f = import_flight(log, ChannelMap.load(tmp_path / "map.toml"))
    assert np.all(np.isfinite(f["alpha_rad"]))
    assert np.allclose(np.diff(f.time_s), 0.01)
    pq = export(f, tmp_path / "flight.parquet")
    back = FlightData.read(pq)
    pd.testing.assert_frame_equal(back.frame, f.frame)
    with pytest.raises(AerosimError, match="must end in .csv or .parquet"):
        export(f, tmp_path / "flight.txt")


def test_fixed_rate_time(tmp_path):
    text = MAP.replace('column = "T"\nunit = "ms"', "rate_hz = 25.0")
    log, cmap = _write(tmp_path, _log(50), text)
    assert np.allclose(import_flight(log, cmap).time_s, np.arange(50) / 25.0)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_csv_reader_properties(tmp_path_factory, data):
    """Whatever the log, the reader either returns strictly increasing time and finite SI channels
    equal to the converted source values, or raises an AerosimError naming the file; never anything
    else, and it never writes."""
    n = data.draw(st.integers(2, 40))
    dts = data.draw(st.lists(st.sampled_from([0.0, -5.0, 10.0, 20.0, 500.0]), min_size=n - 1, max_size=n - 1))
    t = np.concatenate([[0.0], np.cumsum(dts)])
    aoa = data.draw(st.lists(st.one_of(st.floats(-20, 20), st.just(float("nan"))), min_size=n, max_size=n))
    frame = pd.DataFrame({"T": t, "AOA": aoa})
    tmp = tmp_path_factory.mktemp("prop")
    log = tmp / "log.csv"
    frame.to_csv(log, index=False)
    cmap = ChannelMap.from_dict({"time": {"column": "T", "unit": "ms"},
                                 "channels": {"alpha_rad": {"column": "AOA", "unit": "deg"}}}, "map")
    before = sorted(p.name for p in tmp.iterdir())
    try:
        f = import_flight(log, cmap)
    except AerosimError as exc:
        assert str(log) in str(exc) or "map" in str(exc)
    else:
        assert np.all(np.diff(f.time_s) > 0)
        a = f["alpha_rad"]
        assert np.all(np.isfinite(a))
        ok = np.isfinite(np.asarray(aoa))
        assert np.allclose(a[ok], np.radians(np.asarray(aoa)[ok]))
    assert sorted(p.name for p in tmp.iterdir()) == before


def test_shipped_c172_log_imports_for_every_job(tmp_path):
    out = tmp_path / "flight"
    args = ["import", str(C172 / "logs" / "flight_log.csv"), "--map", str(C172 / "logs" / "channel_map.toml"),
            "--aircraft", str(C172), "--out", str(out)]
    for job in ("replay", "identify", "check", "output-error"):
        args += ["--for", job]
    assert main(args) == 0
    f = FlightData.read(out / "flight.csv")
    assert f.frame.shape[0] == 6001 and "thrust_n" in f.frame.columns
    assert np.median(f["az_m_s2"]) == pytest.approx(-9.8, abs=0.3)


def test_a_parquet_flight_folder_feeds_the_other_commands(tmp_path):
    """import --format parquet writes flight.parquet; a command given the folder reads it."""
    out = tmp_path / "flight"
    assert main(["import", str(C172 / "logs" / "flight_log.csv"), "--map", str(C172 / "logs" / "channel_map.toml"),
                 "--format", "parquet", "--out", str(out)]) == 0
    assert (out / "flight.parquet").is_file() and not (out / "flight.csv").exists()
    rep = tmp_path / "replay"
    assert main(["replay", str(out), "--aircraft", str(C172), "--params", str(C172 / "params" / "preflight.json"),
                 "--start", "0", "--end", "10", "--out", str(rep)]) == 0
    assert (rep / "metrics.csv").is_file()

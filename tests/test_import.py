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


# --- what other data systems write (issue 24) -------------------------------------------------

def _text_log(tmp_path, frame: pd.DataFrame, sep: str = " ", header: bool = False, preamble: str = "") -> Path:
    log = tmp_path / "log.dat"
    body = frame.to_csv(sep=sep, index=False, header=header, float_format="%.6f")
    if sep == " ":
        body = "\n".join("   ".join(line.split(" ")) for line in body.splitlines()) + "\n"
    log.write_text(preamble + body)
    return log


FILE_MAP = MAP.replace('[time]', '[file]\nformat = "whitespace"\nheader = false\ncolumns = '
                       '["T", "AOA", "Q", "NZ", "NX", "NY", "ALT", "V", "PS"]\nskip_rows = 2\n\n[time]')


def test_whitespace_without_header_and_a_preamble(tmp_path):
    frame = _log()
    log = _text_log(tmp_path, frame, preamble="RECORDER 7 FLIGHT 12\nCHANNELS 9\n")
    f = import_flight(log, ChannelMap.from_dict(__import__("tomllib").loads(FILE_MAP), "map"))
    assert f.frame.shape[0] == len(frame)
    assert np.allclose(f["alpha_rad"], np.radians(frame["AOA"]), atol=1e-8)
    # a cut row is named by its file row (the preamble counted)
    log.write_text(log.read_text().replace(log.read_text().splitlines()[10] + "\n",
                                           " ".join(log.read_text().splitlines()[10].split()[:5]) + "\n"))
    with pytest.raises(AerosimError, match=r"log.dat: row 11 has 5 cells where \[file\] columns names 9"):
        import_flight(log, ChannelMap.from_dict(__import__("tomllib").loads(FILE_MAP), "map"))


def test_a_first_row_of_numbers_is_not_taken_for_a_header(tmp_path):
    log = tmp_path / "log.csv"
    _log().to_csv(log, index=False, header=False)
    with pytest.raises(AerosimError, match=r"log.csv: the header \(row 1\) is all numbers .* header = false and "
                                           r"columns = "):
        import_flight(log, ChannelMap.from_dict(__import__("tomllib").loads(MAP), "map"))


def test_fixed_width_and_semicolons(tmp_path):
    frame = _log(50)
    widths = [12] * frame.shape[1]
    log = tmp_path / "log.fw"
    log.write_text("".join("".join(f"{v:12.5f}" for v in row) + "\n" for row in frame.to_numpy()))
    text = MAP.replace('[time]', f'[file]\nformat = "fixed"\nheader = false\nwidths = {widths}\ncolumns = '
                       f'{list(frame.columns)}\n\n[time]'.replace("'", '"'))
    f = import_flight(log, ChannelMap.from_dict(__import__("tomllib").loads(text), "map"))
    assert np.allclose(f["q_rad_s"], np.radians(frame["Q"]), atol=1e-7)
    semi = tmp_path / "log.csv"
    frame.to_csv(semi, index=False, sep=";")
    f2 = import_flight(semi, ChannelMap.from_dict(__import__("tomllib").loads(
        MAP.replace("[time]", '[file]\ndelimiter = ";"\n\n[time]')), "map"))
    assert np.allclose(f2["q_rad_s"], np.radians(frame["Q"]))


def test_a_channel_as_an_expression_of_columns(tmp_path):
    frame = _log().assign(**{"FN-L": 900.0, "FN_R": 850.0})
    text = MAP + 'thrust_n = { expr = "`FN-L` + FN_R", unit = "lbf" }\n'
    log, cmap = _write(tmp_path, frame, text)
    f = import_flight(log, cmap)
    assert np.allclose(f["thrust_n"], 1750.0 * 4.4482216152605)
    for expr, msg in (("FN_R + __import__('os')", r"unknown function '__import__'"),
                      ("FN_R.real", r"only columns, numbers"), ("FN_R +", r"not valid"),
                      ("sqr(FN_R)", r"unknown function 'sqr' \(did you mean 'sqrt'\?\)"), ("FN_X + FN_R", r"'FN_X'")):
        p = tmp_path / "bad.toml"
        p.write_text(MAP + f'thrust_n = {{ expr = "{expr}", unit = "lbf" }}\n')
        with pytest.raises(AerosimError, match=msg):
            import_flight(log, ChannelMap.load(p))


def test_derived_channels_through_the_standard_atmosphere(tmp_path):
    from ambiance import Atmosphere

    h = 3000.0 + 20 * np.arange(200) / 50.0
    atm = Atmosphere(h)
    frame = _log().assign(PS=atm.pressure / 100.0, V=150.0 + 0 * h, SAT=atm.temperature - 273.15 + 10.0,
                          RHO=atm.density)
    text = (MAP.replace('h_m = { column = "ALT", unit = "ft" }\n', "")
            + '\n[derived]\nh_m = "static_pressure"\n'
              'mach = { from = "tas", temperature = { column = "SAT", unit = "degC" } }\n')
    log, cmap = _write(tmp_path, frame, text)
    f = import_flight(log, cmap)
    assert np.allclose(f["h_m"], h, atol=0.5)
    # ISA+10: the speed of sound of the recorded temperature, not of ISA at the altitude
    assert np.allclose(f["mach"], 150 * 0.514444 / np.sqrt(1.4 * 287.05287 * (atm.temperature + 10.0)), rtol=1e-6)
    dens = (MAP.replace('h_m = { column = "ALT", unit = "ft" }\n', "").replace('tas_m_s = { column = "V", unit = "kt" }\n',
                                                                              'mach = { column = "V", scale = 0.002 }\n')
            + '\n[derived]\nh_m = { from = "density", density = { column = "RHO", unit = "kg/m^3" } }\n'
              'tas_m_s = "mach"\n')
    log, cmap = _write(tmp_path, frame, dens)
    f = import_flight(log, cmap)
    assert np.allclose(f["h_m"], h, atol=0.5)
    assert np.allclose(f["tas_m_s"], 0.3 * atm.speed_of_sound, rtol=1e-4)
    for bad, msg in (('h_m = "barometric"', r"unknown method 'barometric'"),
                     ('h_m = { from = "density" }', r"give the air density"),
                     ('q_rad_s = "tas"', r"q_rad_s cannot be derived")):
        with pytest.raises(AerosimError, match=msg):
            ChannelMap.from_dict(__import__("tomllib").loads(MAP.replace('h_m = { column = "ALT", unit = "ft" }\n', "")
                                                             + f"\n[derived]\n{bad}\n"), "map")
    # a job that needs Mach names the derivation that would give it
    with pytest.raises(AerosimError, match=r'mach \(\[derived\] mach = "tas"'):
        import_flight(log, ChannelMap.from_dict(__import__("tomllib").loads(MAP), "map"), jobs=("check", "replay"))


def test_heading_wraps_are_unwrapped_and_smeared_wraps_repaired():
    from aerosim.angles import repair_wraps

    t = np.arange(400) / 10.0
    true = np.radians(10.0 - 1.0 * t)                # a turn through north at 1 deg/s
    wrapped = np.radians(np.degrees(true) % 360.0)
    k = int(np.flatnonzero(np.abs(np.diff(wrapped)) > np.pi)[0])
    smeared = wrapped.copy()
    smeared[k + 1], smeared[k + 2] = np.radians(240.0), np.radians(120.0)
    x, reps = repair_wraps(t, smeared, "psi_rad", "log")
    assert len(reps) == 1 and reps[0].samples == 2 and reps[0].turns == -1 and reps[0].first_row == k + 3
    assert np.allclose(x - x[0] + true[0], true, atol=1e-9)
    spike = wrapped.copy()
    spike[50] += np.pi                               # a one-sample 180 deg glitch
    x, reps = repair_wraps(t, spike, "psi_rad", "log")
    assert [r.turns for r in reps] == [0, -1] and abs(x[50] - true[50] - (x[0] - true[0])) < 1e-9
    flip = wrapped.copy()
    flip[200:] += np.pi                              # a jump that stays: not a wrap
    with pytest.raises(AerosimError, match=r"log: psi_rad jumps by -?1[78]\d\.\d deg at rows 201-202"):
        repair_wraps(t, flip, "psi_rad", "log")


def test_a_vertical_passage_is_not_taken_for_a_wrap():
    """Through theta = -90 deg heading and bank flip by 180 deg (a DTFT1 dive does): kinematics, kept."""
    from aerosim.angles import repair_wraps

    t = np.arange(200) / 100.0
    theta = np.radians(-89.0 - 0.5 * np.sin(np.pi * t))          # passes -89.5 deg ... stays near vertical
    psi = np.where(t < 1.0, 0.01, np.pi + 0.01)                    # the 180-deg flip
    with pytest.raises(AerosimError, match="not a whole number of turns"):
        repair_wraps(t, psi, "psi_rad", "log")
    x, reps = repair_wraps(t, psi, "psi_rad", "log", theta=theta)
    assert reps == [] and np.array_equal(x, psi)

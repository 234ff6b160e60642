"""The synthetic world: DTFT1 envelope, determinism, effects, the database stand-in, the wall."""

from __future__ import annotations

import ast
import functools
import math

import numpy as np
import pandas as pd
import pytest

from aerosim.adb import AeroDatabase
from aerosim.errors import AerosimError
from aerosim.vehicle import Vehicle
from aerosim.world import EFFECTS, fly, parse_effect, truth_parameters, world_base, world_truth
from aerosim.world.adb_standin import COEFFICIENT_UNCERTAINTY, TRANSONIC_FACTOR, build_database

from conftest import FTB1, ROOT


@pytest.fixture(scope="module")
def nominal():
    return fly("dtft1", seed=3)


@pytest.fixture(scope="module")
def nominal_clean_sensors():
    return fly("dtft1", noise=False)


def test_dtft1_matches_the_published_envelope(nominal):
    c = nominal.clean
    t = c["time_s"].to_numpy()
    mach = c["mach"].to_numpy()
    assert abs(np.interp(17.0, t, mach) - 0.57) <= 0.05
    # the published state at the safety mode (t = 39 s: M 1.04, h 13,885 m) and the window's peak (~1.08)
    assert abs(np.interp(39.0, t, mach) - 1.04) <= 0.02
    assert abs(np.interp(39.0, t, c["h_m"].to_numpy()) - 13_885) <= 500
    assert 1.04 <= mach[t <= 44].max() <= 1.10
    w = (t >= 20) & (t <= 38)
    alpha = np.degrees(c["alpha_rad"].to_numpy()[w])
    assert np.all(np.abs(alpha - 7.0) <= 1.0)
    assert np.max(np.abs(np.degrees(c["beta_rad"]))) < 0.5
    peak = np.argmax(np.where(t < 40, mach, 0.0))  # the supersonic part of the controlled flight
    assert 10_000 <= c["h_m"].iloc[peak] <= 15_000
    assert nominal.meta["events"]["safety_mode_s"] == 39.0


def test_safety_mode_at_39s_drives_surfaces_to_neutral_and_excites_the_short_period(nominal):
    c = nominal.clean
    t = c["time_s"].to_numpy()
    de = np.degrees(c["de_rad"].to_numpy())
    q = np.degrees(c["q_rad_s"].to_numpy())
    before = (t > 37) & (t < 39)
    after = (t > 39.5) & (t < 41)
    assert np.all(np.abs(de[before]) > 0.5)
    assert np.all(np.abs(de[after]) < 0.05)
    jump = np.max(np.abs(q[(t > 39) & (t < 40)] - q[(t > 38.9) & (t < 39.0)].mean()))
    assert jump > 3.0  # deg/s: the short period rings


def test_measured_channels_are_canonical_and_separate_from_the_truth(nominal, tmp_path):
    m = nominal.measured.frame
    for ch in ("time_s", "alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "az_m_s2",
               "phi_rad", "theta_rad", "mach", "h_m", "tas_m_s", "elevon_left_rad", "rudder_rad"):
        assert ch in m.columns
    assert not any(c in m.columns for c in ("CL", "Cm", "de_rad"))  # coefficients are not measured
    paths = nominal.write(tmp_path)
    assert paths["flight"].parent == tmp_path and paths["truth"].parent.name == "truth"
    assert "parameters" not in (tmp_path / "flight.json").read_text()
    assert np.diff(m["time_s"]).max() == pytest.approx(0.01)


def test_same_seed_same_flight_to_the_bit_other_seed_other_noise(nominal):
    again = fly("dtft1", seed=3)
    pd.testing.assert_frame_equal(nominal.measured.frame, again.measured.frame, check_exact=True)
    other = fly("dtft1", seed=4)
    pd.testing.assert_frame_equal(nominal.clean, other.clean, check_exact=True)  # same physics
    assert not np.array_equal(nominal.measured["q_rad_s"], other.measured["q_rad_s"])


#: Sensor noise 1 sigma (vehicle.toml) of the channels compared below.
_NOISE = {"alpha_rad": 0.0026, "beta_rad": 0.0026, "q_rad_s": 0.0012, "p_rad_s": 0.0012, "theta_rad": 0.0009,
          "az_m_s2": 0.02, "mach": 0.002, "h_m": 5.0, "ve_m_s": 0.1, "elevon_left_rad": math.radians(0.05)}


@functools.lru_cache(maxsize=None)
def _clean_flight(effect: str):
    """DTFT1 with one effect and no sensor noise, flown once for the tests of this module."""
    return fly("dtft1", effects=[effect], noise=False)


@pytest.mark.parametrize("effect", sorted(EFFECTS))
def test_every_effect_changes_the_measured_flight_beyond_noise(effect, nominal_clean_sensors):
    base = nominal_clean_sensors.measured.frame
    f = _clean_flight(effect)
    m = f.measured.frame
    ratio = {c: float(np.max(np.abs(m[c] - base[c])) / s) for c, s in _NOISE.items()}
    assert max(ratio.values()) > 5.0, ratio
    assert f.truth["effects"] == {effect: EFFECTS[effect].resolve()}


def test_the_out_of_library_effects_act_on_the_imu_only(nominal_clean_sensors):
    """The structural mode rings at its natural frequency in the IMU's pitch rate (the peak of the
    difference's spectrum, found by numpy's FFT here, within 0.3 Hz of 6 Hz), and its vertical
    acceleration is the mode shape times the slope acceleration: the flight path itself (alpha,
    theta, the air data) does not change to the bit. The saturated gyros read the clean rates
    inside their range and their range outside it."""
    base = nominal_clean_sensors.measured.frame
    mode = _clean_flight("structural_mode").measured.frame
    for c in ("alpha_rad", "theta_rad", "mach", "p_rad_s", "r_rad_s"):
        assert np.array_equal(mode[c].to_numpy(), base[c].to_numpy()), c
    dq = (mode["q_rad_s"] - base["q_rad_s"]).to_numpy()
    dt = float(np.median(np.diff(base["time_s"])))
    spectrum = np.abs(np.fft.rfft(dq - dq.mean()))
    freq = np.fft.rfftfreq(dq.size, dt)
    assert abs(freq[np.argmax(spectrum)] - EFFECTS["structural_mode"].resolve()["freq_hz"]) < 0.3
    daz = (mode["az_m_s2"] - base["az_m_s2"]).to_numpy()
    slope_acc = np.gradient(dq, dt)   # the slope rate's derivative, by finite differences
    k = float(np.dot(daz, slope_acc) / np.dot(slope_acc, slope_acc))
    assert k == pytest.approx(EFFECTS["structural_mode"].resolve()["dz_per_slope_m"], rel=0.1)

    limit = math.radians(1.5)
    sat = fly("dtft1", effects=["gyro_saturation=1.5"], noise=False).measured.frame
    for c in ("p_rad_s", "q_rad_s", "r_rad_s"):
        inside = np.abs(base[c]) < limit
        assert np.array_equal(sat[c][inside], base[c][inside]), c
        assert np.allclose(sat[c][~inside], np.sign(base[c][~inside]) * limit), c
    assert (np.abs(base["q_rad_s"]) >= limit).sum() > 10


def test_floating_elevons_give_under_their_hinge_moments_behind_the_position_sensors():
    """delta_eff = delta_ram - (qbar / qbar_ref) (k_d delta_ram + k_a alpha), with the dynamic
    pressure and alpha of the state the step starts from (numpy here, on the clean record); the
    position sensors read the rams, and the rudder does not float."""
    f = _clean_flight("surface_float")
    c, e = f.clean, EFFECTS["surface_float"].resolve()
    load = c["qbar_pa"].to_numpy()[:-1] / e["qbar_ref_pa"]
    for s in ("elevon_left", "elevon_right"):
        ram = c[f"{s}_rad"].to_numpy()[1:]
        expected = ram - load * (e["per_deflection"] * ram + e["per_alpha_rad"] * c["alpha_rad"].to_numpy()[:-1])
        np.testing.assert_allclose(c[f"{s}_effective_rad"].to_numpy()[1:], expected, atol=1e-9)
        assert np.max(np.abs(ram - expected)) > np.radians(0.1)
    assert np.array_equal(c["rudder_effective_rad"], c["rudder_rad"])
    m = f.measured.frame
    assert np.array_equal(m["elevon_left_rad"], np.interp(m["time_s"], c["time_s"], c["elevon_left_rad"]))


def test_effect_specs_parse_and_bad_ones_are_named():
    assert parse_effect("wake_lag") == ("wake_lag", {})
    assert parse_effect("wake_lag=6") == ("wake_lag", {"lag_lengths": 6.0})
    assert parse_effect("gust:amplitude_m_s=3,start_s=30") == ("gust", {"amplitude_m_s": 3.0, "start_s": 30.0})
    with pytest.raises(AerosimError, match="unknown effect 'wake'"):
        parse_effect("wake")
    with pytest.raises(AerosimError, match="no parameter 'speed'"):
        parse_effect("gust:speed=3")


def test_truth_holds_the_table1_postflight_values():
    """Table 1's gains at the paper's postflight estimates, on a base whose values of them are mostly
    near the paper's preflight column: 12 of 16 within a factor 1.5 for the MAP fit (not C_D's two uw
    gains, which the database does not tell from its uu and ww ones at one alpha, C_L's supersonic
    delta_e gain and C_m's supersonic uw gain); the plain fit had 9."""
    from aerosim.world.truth import TABLE1, table1_postflight

    preflight = world_base(FTB1)
    truth = truth_parameters(preflight)
    assert truth.value("CL.F_uw.Fsup") == 7.97 and truth.value("Cm.F_uu.Fsup") == 0.004
    assert len(table1_postflight()) == len(TABLE1) == 16
    image = truth_parameters(preflight, draw=False)
    assert len(np.argwhere(image.values != preflight.values)) == 16  # the model's image: Table 1 alone
    from aerosim.catalog import table1_gain

    near = [s for s, (pre, _, _) in TABLE1.items()
            if 1 / 1.5 <= preflight.value(".".join(table1_gain(s))) / pre <= 1.5]
    assert len(near) >= 12, near


def test_truth_is_off_the_preflight_everywhere_by_its_uncertainty():
    """Every free parameter outside Table 1 is moved by a draw of its 1 sigma: the z-scores are a
    standard normal sample (the same on every call), the fixed parameters are untouched."""
    from aerosim.world.truth import table1_ratios

    preflight = world_base(FTB1)
    truth = truth_parameters(preflight)
    assert np.array_equal(truth.values, truth_parameters(preflight).values)
    listed = set(table1_ratios())
    others = [n for n in preflight.free_names if n not in listed]
    z = np.array([(truth.value(n) - preflight.value(n)) / preflight.std[preflight.index(n)] for n in others])
    assert len(others) >= 100 and np.all(z != 0.0)
    assert abs(np.mean(z)) < 0.3 and 0.8 < np.std(z) < 1.2 and np.max(np.abs(z)) < 4.5
    fixed = ~preflight.free
    assert np.array_equal(truth.values[fixed], preflight.values[fixed])


def test_the_worlds_vehicle_does_not_move_with_the_shipped_preflight_set(tmp_path):
    """The truth starts from the world's own frozen base (world/truth_base.json), not from the
    preflight set identification starts from: refitting or replacing params/preflight.json leaves
    the flights' truth and FCS as they are."""
    import shutil

    from aerosim.params import ParameterSet

    assert (FTB1 / "world" / "truth_base.json").is_file()
    copy = tmp_path / "ftb1"
    shutil.copytree(FTB1, copy, ignore=shutil.ignore_patterns("jsbsim"))
    shutil.copy(FTB1 / "params" / "prior.json", copy / "params" / "preflight.json")
    a = fly("dtft1", noise=False, duration_s=3.0)
    b = fly("dtft1", noise=False, duration_s=3.0, aircraft_dir=copy)
    assert a.truth["parameters"] == b.truth["parameters"]
    assert np.array_equal(a.clean["q_rad_s"].to_numpy(), b.clean["q_rad_s"].to_numpy())
    assert ParameterSet.from_dict(a.truth["parameters"]).values.tolist() == world_truth(FTB1).values.tolist()


def test_dtft2_is_a_different_longer_flight():
    f = fly("dtft2", noise=False)
    c = f.clean
    assert c["time_s"].iloc[-1] == pytest.approx(140.0)
    assert 1.15 <= c["mach"].max() <= 1.3
    assert np.degrees(c["phi_rad"]).abs().max() > 20      # turns
    assert np.degrees(c["beta_rad"]).abs().max() > 1.0    # with sideslip


# --------------------------------------------------------------------------- the database
def test_shipped_database_is_the_standin_and_loads_back(tmp_path):
    db = AeroDatabase.load(FTB1 / "adb")
    fresh = build_database(Vehicle.load(FTB1))
    fresh.save(tmp_path)
    assert (tmp_path / "adb.csv").read_bytes() == (FTB1 / "adb" / "adb.csv").read_bytes()
    assert (tmp_path / "adb.json").read_bytes() == (FTB1 / "adb" / "adb.json").read_bytes()
    grid = db.meta["sweeps"]
    for name, axes in grid.items():
        n = int(np.prod([len(v) for v in axes.values()]))
        assert len(db.sweep(name)) == n
    static = db.sweep("static").frame
    assert sorted(static["mach"].unique()) == pytest.approx(grid["static"]["mach"])
    assert np.allclose(np.degrees(sorted(static["alpha_rad"].unique())), np.arange(-4, 17, 2))


def test_database_uncertainty_is_what_its_metadata_says():
    db = AeroDatabase.load(FTB1 / "adb")
    f = db.frame
    unc = db.meta["uncertainty"]["coefficients"]
    k = unc["k"]
    assert k == TRANSONIC_FACTOR
    for c, v in unc["values"].items():
        assert (v["a"], v["r"]) == COEFFICIENT_UNCERTAINTY[c]
        expect = (v["a"] + v["r"] * f[c].abs()) * (1 + k * np.exp(-(((f["mach"] - 1.0) / 0.08) ** 2)))
        assert np.allclose(f[f"sigma_{c}"], expect, rtol=1e-8)
    d = db.meta["uncertainty"]["derivatives"]
    assert len(d["mach"]) == len(d["values"]["CL_alpha"]["sigma_fraction"])


def test_database_is_not_the_structured_model(preflight):
    """The stand-in comes from other physics: the preflight model misses it by a visible margin."""
    from aerosim.aero import StructuredAeroModel

    db = AeroDatabase.load(FTB1 / "adb")
    model = StructuredAeroModel(preflight)
    pred = model.coefficients(db.states()).as_array()
    err = np.abs(pred - db.coefficients())
    span = np.ptp(db.coefficients(), axis=0)
    assert np.max(err / span) > 0.01


def test_database_errors_name_the_file_and_row(tmp_path):
    build_database(Vehicle.load(FTB1)).save(tmp_path)
    text = (tmp_path / "adb.csv").read_text().splitlines()
    cells = text[5].split(",")
    cells[12] = "nan"
    text[5] = ",".join(cells)
    (tmp_path / "adb.csv").write_text("\n".join(text) + "\n")
    with pytest.raises(AerosimError, match=r"adb\.csv: column 'CL' not a finite number at row 6"):
        AeroDatabase.load(tmp_path)


# --------------------------------------------------------------------------- the wall
def test_no_module_outside_world_imports_it():
    """Only aerosim.world holds a truth; the CLI may reach it only in its `aerosim world` commands
    (aerosim/cli/world.py),
    the diagnosis only in its benchmark (aerosim.gap.bench: to fly scenarios and score answers) and
    the study only in its data source (aerosim.study.data: to make the data, and the truth column),
    the speed benchmark (aerosim.bench) only to make a flight to time things on."""
    offenders = []
    for path in sorted((ROOT / "aerosim").rglob("*.py")):
        rel = path.relative_to(ROOT / "aerosim")
        if rel.parts[0] == "world" or rel.as_posix() in ("gap/bench.py", "study/data.py", "bench.py"):
            continue
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.ImportFrom):
                names = [(node.module or "")] if node.level == 0 else ["." * node.level + (node.module or "")]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            if any(n.startswith(("aerosim.world", ".world", "..world")) for n in names):
                offenders.append((str(rel), node.lineno))
    commands = ROOT / "aerosim" / "cli" / "world.py"
    allowed = {("cli/world.py", n.lineno) for n in ast.walk(ast.parse(commands.read_text()))
               if isinstance(n, ast.FunctionDef) and n.name.startswith("cmd_world_")
               for n in ast.walk(n) if isinstance(n, ast.ImportFrom)}
    assert [o for o in offenders if o not in allowed] == []


def test_world_cli_commands(tmp_path):
    from aerosim.cli import main

    assert main(["world", "fly", "--scenario", "dtft1", "--effect", "gust=4", "--seed", "2",
                 "--out", str(tmp_path / "f")]) == 0
    import json

    s = json.loads((tmp_path / "f" / "summary.json").read_text())
    assert s["effects"]["gust"]["amplitude_m_s"] == 4.0 and s["rows"] == 6001
    assert (tmp_path / "f" / "truth" / "truth.json").is_file() and (tmp_path / "f" / "flight.png").is_file()
    assert main(["world", "adb", "--out", str(tmp_path / "adb")]) == 0
    assert AeroDatabase.load(tmp_path / "adb").meta["synthetic"] is True
    assert main(["world", "fly", "--effect", "nope", "--out", str(tmp_path / "g")]) == 2
    assert main(["world", "fly", "--hardship", "no_gps", "--hardship", "late_start=30", "--out", str(tmp_path / "h")]) == 0
    s = json.loads((tmp_path / "h" / "summary.json").read_text())
    assert s["hardships"] == {"no_gps": {}, "late_start": {"start_s": 30.0}} and s["rows"] == 3001
    assert "vn_m_s" not in pd.read_csv(tmp_path / "h" / "flight.csv", nrows=1).columns
    assert main(["world", "fly", "--hardship", "no_radar", "--out", str(tmp_path / "i")]) == 2
    assert not (tmp_path / "i").exists()


def test_the_ramp_gust_is_a_trapezoid():
    from aerosim.world.flight import ramp_gust

    g = EFFECTS["gust_ramp"].resolve()
    a, t0, r, h = g["amplitude_m_s"], g["start_s"], g["rise_s"], g["hold_s"]
    t = np.array([t0 - 1.0, t0, t0 + 0.5 * r, t0 + r, t0 + r + 0.5 * h, t0 + r + h, t0 + 1.5 * r + h, t0 + 2 * r + h])
    np.testing.assert_allclose([ramp_gust(x, g) for x in t], [0, 0, 0.5 * a, a, a, a, 0.5 * a, 0], atol=1e-12)


class _Node:
    """A JSBSim property node's stand-in: the truth's lags read the clock and the airspeed."""

    def __init__(self, v):
        self.v = v

    def get_double_value(self):
        return self.v


def test_the_indicial_lag_follows_wagners_two_exponentials(preflight):
    """A step of alpha at t = 0 seen by the truth's indicial build-up: alpha_eff = alpha (1 - a1
    exp(-t'/T1) - a2 exp(-t'/T2)), T_i = lengths_i L / V, t' lagging one step (the lags hold the
    previous step's alpha over each step) -- the closed form, against the truth's stepping."""
    from aerosim.world.aero import TruthAero
    from aerosim.world.effects import EffectSet

    e = EFFECTS["indicial_lag"].resolve()
    aero = TruthAero(preflight, EffectSet.from_specs(["indicial_lag"]), length_m=8.0)
    clock, vt = _Node(0.0), _Node(200.0 / 0.3048)
    aero.bind(lambda name: {"simulation/sim-time-sec": clock, "velocities/vt-fps": vt}[name])
    dt, step = 0.01, 0.1
    assert aero._indicial_alpha(0.0) == 0.0
    got, want = [], []
    for k in range(1, 300):
        clock.v = k * dt
        got.append(aero._indicial_alpha(step))
        tp = (k - 1) * dt
        T1, T2 = e["lengths1"] * 8.0 / 200.0, e["lengths2"] * 8.0 / 200.0
        want.append(step * (1.0 - e["a1"] * np.exp(-tp / T1) - e["a2"] * np.exp(-tp / T2)))
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_the_lagged_unsteady_terms_follow_a_second_order_step_response(preflight):
    """A step of alpha-dot L/V seen by ``unsteady_lagged``: its C_m increment is cm_alphadot times the
    step response of omega^2 / (s^2 + 2 zeta omega s + omega^2) (scipy's, one step late as every
    lag of the truth is), against the truth's own integration."""
    from scipy.signal import lti, step as step_response

    from aerosim.world.aero import TruthAero
    from aerosim.world.effects import EffectSet

    e = EFFECTS["unsteady_lagged"].resolve()
    aero = TruthAero(preflight, EffectSet.from_specs(["unsteady_lagged"]), length_m=8.0)
    clock, vt = _Node(0.0), _Node(200.0 / 0.3048)
    aero.bind(lambda name: {"simulation/sim-time-sec": clock, "velocities/vt-fps": vt}[name])
    aero._lagged_rates(0.0, 0.0)
    dt, u = 0.005, 0.01
    got = []
    for k in range(1, 400):
        clock.v = k * dt
        got.append(aero._lagged_rates(u, 0.0)[0])
    w, z = e["omega_rad_s"], e["zeta"]
    _, want = step_response(lti([w * w], [1.0, 2 * z * w, w * w]), T=np.arange(0, 399) * dt)
    np.testing.assert_allclose(got, u * want, atol=5e-3 * u)   # (the input reaches the lag one step late)
    base = aero.model.coefficients_one(0.8, 0.1, alphadot_hat=u)
    c = aero.coefficients_one(0.8, 0.1, alphadot_hat=u)
    assert c[4] - base[4] == pytest.approx(e["cm_alphadot"] * aero._rate_lag[0][0], rel=1e-12)


def test_the_other_separation_form_has_a_gaussian_static_characteristic(preflight):
    """``flow_separation_erf``'s static separation point is the share of local stall angles (normal,
    alpha* +- spread) not yet reached: scipy's normal survival function, at a first evaluation
    (before any lag); giving both separation forms is an error."""
    from scipy.stats import norm

    from aerosim.world.aero import TruthAero
    from aerosim.world.effects import EffectSet

    e = EFFECTS["flow_separation_erf"].resolve()
    for alpha_deg in (8.0, 11.0, 13.5):
        aero = TruthAero(preflight, EffectSet.from_specs(["flow_separation_erf"]), length_m=8.0)
        x = aero._separation(np.radians(alpha_deg), 0.0)
        assert x == pytest.approx(norm.sf((alpha_deg - e["alpha_break_deg"]) / e["spread_deg"]), rel=1e-12)
    with pytest.raises(AerosimError, match="two forms of one effect"):
        TruthAero(preflight, EffectSet.from_specs(["flow_separation", "flow_separation_erf"]), length_m=8.0)


def test_the_free_play_holds_the_surface_until_the_ram_has_crossed_it():
    """A slow ram sine through ``surface_backlash``: the effective deflection stays within half the
    free play of the ram, stops at each reversal until the ram has moved the whole width back, and
    the linkage passes the slow motion with unit gain."""
    from aerosim.world.flight import _Backlash

    width, dt = np.radians(0.3), 0.005
    link = _Backlash(width, 35.0, 0.5, dt)
    t = np.arange(0.0, 20.0, dt)
    ram = np.radians(2.0) * np.sin(2 * np.pi * 0.05 * t)
    out = np.array([link.step(x, k > 0) for k, x in enumerate(ram)])
    late = t > 0.5
    assert np.max(np.abs(out[late] - ram[late])) < 0.5 * width * 1.15   # (and the linkage's small lag)
    top = int(np.argmax(ram))                      # the reversal at the sine's top
    held = (ram[top:] > ram[top] - 0.9 * width) & (np.arange(t.size - top) < 2000)
    assert np.ptp(out[top:][held]) < 0.05 * width  # the far side has not moved
    assert np.max(out) == pytest.approx(np.max(ram) - 0.5 * width, rel=0.02)


def test_the_control_knee_is_piecewise_linear_in_the_deflection():
    """Against np.interp through the knee's breakpoints (odd in the deflection)."""
    from aerosim.world.aero import control_knee

    e = EFFECTS["control_knee"].resolve()
    k, s = np.radians(e["knee_deg"]), e["slope_beyond"]
    d = np.radians(np.linspace(-3.0, 3.0, 61))
    top = np.radians(3.0)
    table = np.interp(d, [-top, -k, k, top], [-(k + s * (top - k)), -k, k, k + s * (top - k)])
    np.testing.assert_allclose([control_knee(x, k, s) for x in d], table, rtol=0, atol=1e-15)


def test_the_skewed_transonic_break_rises_to_its_peak_and_recovers_exponentially():
    from scipy.integrate import trapezoid

    from aerosim.world.aero import skewed_break

    e = EFFECTS["transonic_skewed"].resolve()
    m0, r, d = e["mach_onset"], e["rise"], e["decay"]
    assert skewed_break(m0 - 0.01, m0, r, d) == 0.0 and skewed_break(m0 + 0.5 * r, m0, r, d) == pytest.approx(0.5)
    assert skewed_break(m0 + r, m0, r, d) == pytest.approx(1.0)
    assert skewed_break(m0 + r + d, m0, r, d) == pytest.approx(math.exp(-1.0))
    mach = np.linspace(m0 - 0.1, m0 + 0.5, 601)
    shape = np.array([skewed_break(m, m0, r, d) for m in mach])
    peak = mach[np.argmax(shape)]
    # skewed: the area beyond the peak (the slow recovery) is larger than the rise's, r / 2 against d
    assert trapezoid(shape[mach > peak], mach[mach > peak]) > 2 * trapezoid(shape[mach <= peak], mach[mach <= peak])


def test_the_vanes_follow_a_second_order_step_response_and_read_the_upwash():
    """A step of alpha through ``vane_dynamics`` against the closed-form underdamped response,
    y = 1 - exp(-zeta w t) sin(w_d t + acos zeta) / sqrt(1 - zeta^2); a lift coefficient adds
    its upwash; beta is read with its scale factor."""
    from aerosim.world.sensors import _vane_readings

    e = EFFECTS["vane_dynamics"].resolve()
    w, z = e["omega_rad_s"], e["zeta"]
    t = np.arange(0.0, 2.0, 0.001)
    step = np.where(t >= 0.5, np.radians(1.0), 0.0)
    clean = pd.DataFrame({"time_s": t, "tas_m_s": 200.0, "alpha_rad": step, "beta_rad": step, "q_rad_s": 0.0,
                          "r_rad_s": 0.0, "CL": 0.2})
    alpha, beta = _vane_readings(clean, 0.0, e)
    tau = np.clip(t - 0.5, 0.0, None)
    wd = w * math.sqrt(1 - z * z)
    response = 1.0 - np.exp(-z * w * tau) * np.sin(wd * tau + math.acos(z)) / math.sqrt(1 - z * z)
    upwash = np.radians(e["upwash_deg_per_cl"]) * 0.2
    after = t >= 0.5
    # (lsim holds the input between samples: a 1-ms grid is within 1e-3 of the step's size)
    np.testing.assert_allclose(alpha[after] - upwash, np.radians(1.0) * response[after], atol=np.radians(1.0) * 2e-2)
    np.testing.assert_allclose(alpha[~after], upwash, atol=1e-12)
    assert beta[-1] == pytest.approx(np.radians(1.0) * e["beta_scale"], rel=1e-3)
    assert np.max(alpha - upwash) > np.radians(1.0) * (1 + 0.5 * math.exp(-z * math.pi / math.sqrt(1 - z * z)))


def test_the_slosh_mass_follows_a_damped_spring_under_the_specific_force():
    """Under a constant deceleration the liquid moves forward to f / w^2, overshooting as the
    closed-form step response of a damped oscillator does; the CG moves forward by its share."""
    from aerosim.world.flight import _Slosh

    e = EFFECTS["cg_slosh"].resolve()
    mass, dt, fx = 1000.0, 0.005, -5000.0            # 5 m/s^2 of deceleration
    s = _Slosh(e, mass, dt)
    t = np.arange(1, 1601) * dt
    xi = []
    for _ in t:
        s.step(fx)
        xi.append(s.xi)
    w, z = 2 * math.pi * e["freq_hz"], e["zeta"]
    wd = w * math.sqrt(1 - z * z)
    exact = 5.0 / w ** 2 * (1 - np.exp(-z * w * t) * (np.cos(wd * t) + z / math.sqrt(1 - z * z) * np.sin(wd * t)))
    np.testing.assert_allclose(xi, exact, atol=2e-3 * 5.0 / w ** 2)
    assert s.cg_forward_m == pytest.approx(e["slosh_fraction"] * xi[-1])


def test_the_jet_wind_peaks_at_its_core_and_the_drogue_snatches_then_holds():
    from aerosim.world.effects import EffectSet
    from aerosim.world.flight import drogue_force, wind_ned

    fx = EffectSet.from_specs(["wind_jet"])
    w = fx.get("wind_jet")
    speed = lambda h: math.hypot(*wind_ned(fx, h))   # noqa: E731
    assert speed(w["altitude_m"]) == pytest.approx(w["speed_m_s"])
    assert speed(w["altitude_m"] + w["width_m"]) == pytest.approx(
        w["background_m_s"] + (w["speed_m_s"] - w["background_m_s"]) * math.exp(-0.5))
    assert speed(w["altitude_m"] - 10 * w["width_m"]) == pytest.approx(w["background_m_s"], rel=1e-9)
    north, east = wind_ned(fx, w["altitude_m"])
    assert east == pytest.approx(w["speed_m_s"]) and abs(north) < 1e-9   # (from the west, towards the east)
    with pytest.raises(AerosimError, match="two forms of one wind"):
        fly("dtft1", effects=["wind", "wind_jet"], duration_s=1.0, noise=False)

    d = EFFECTS["drogue_snatch"].resolve()
    t0, ti, peak = d["start_s"], d["inflation_s"], d["snatch"] * d["force_n"]
    assert drogue_force(t0, d) == 0.0 and drogue_force(t0 + 0.5 * ti, d) == pytest.approx(0.25 * peak)
    assert drogue_force(t0 + ti, d) == pytest.approx(peak)
    assert drogue_force(t0 + ti + 3 * d["decay_s"], d) == pytest.approx(
        d["force_n"] + (peak - d["force_n"]) * math.exp(-3.0))
    assert drogue_force(t0 + d["duration_s"], d) == 0.0


def test_the_drogue_pulls_against_the_flow_and_the_slosh_moves_the_trim(nominal_clean_sensors):
    """In flight: the drogue decelerates along the flow from its line stretch on; the liquid
    sloshing forward as the drag builds moves the CG forward, so the alpha-holding flight control
    trims with more nose-up elevon than against the same static offset held fixed, the more so
    the harder the vehicle decelerates."""
    base = nominal_clean_sensors.clean
    drogue = _clean_flight("drogue_snatch").clean
    d = EFFECTS["drogue_snatch"].resolve()
    t = base["time_s"].to_numpy()
    before, during = t < d["start_s"] - 0.01, (t > d["start_s"] + 0.3) & (t < d["start_s"] + 1.0)
    np.testing.assert_allclose(drogue["ax_m_s2"][before], base["ax_m_s2"][before], atol=1e-9)
    assert np.mean(drogue["ax_m_s2"][during] - base["ax_m_s2"][during]) < -2.0
    slosh = _clean_flight("cg_slosh").clean
    static = _clean_flight("cg_offset").clean            # 0.10 m aft: the slosh's offset at rest
    de = slosh["de_rad"].to_numpy() - static["de_rad"].to_numpy()
    decel = -static["ax_m_s2"].to_numpy()
    hard, soft = (t > 20.0) & (t < 38.0) & (decel > 4.0), (t > 12.0) & (decel < 1.0)
    assert np.mean(de[hard]) < -math.radians(0.02) and abs(np.mean(de[soft])) < 0.3 * abs(np.mean(de[hard]))


# --------------------------------------------------------------------------- flight-test hardships
def test_no_gps_and_a_late_start_cut_the_record_and_change_nothing_else(nominal):
    from aerosim.world.hardships import GPS_CHANNELS

    hard = fly("dtft1", seed=3, hardships=["no_gps", "late_start=20"])
    m, n = hard.measured.frame, nominal.measured.frame
    assert not set(GPS_CHANNELS) & set(m.columns) and set(GPS_CHANNELS) <= set(n.columns)
    assert m["time_s"].iloc[0] == pytest.approx(20.0) and m["time_s"].iloc[-1] == n["time_s"].iloc[-1]
    later = n[n["time_s"] >= 20.0 - 1e-9].reset_index(drop=True)
    pd.testing.assert_frame_equal(m, later[m.columns])          # the same flight, the same noise
    assert hard.truth["parameters"] == nominal.truth["parameters"]
    assert hard.meta["hardships"] == {"no_gps": {}, "late_start": {"start_s": 20.0}}


def test_a_heading_through_north_wraps_the_record_and_not_the_flight(nominal):
    hard = fly("dtft1", seed=3, hardships=["heading_wrap"])
    psi = hard.measured.frame["psi_rad"].to_numpy()
    assert psi.min() >= 0.0 and psi.max() < 2 * np.pi
    seg = (hard.measured.frame["time_s"] > 17) & (hard.measured.frame["time_s"] < 45)
    assert np.any(psi[seg] < np.radians(1.0)) and np.any(psi[seg] > np.radians(359.0))   # both sides of north
    heading = np.degrees(np.unwrap(psi))
    assert np.ptp(heading[seg]) < 5.0                   # a crossing, not a spin
    # the heading matters to the flight only through the Earth's rotation
    for c in ("alpha_rad", "q_rad_s", "mach"):
        assert np.max(np.abs(hard.clean[c] - nominal.clean[c])) < 2e-3 * max(1.0, np.max(np.abs(nominal.clean[c])))


def test_a_trim_change_and_a_speed_drift_move_the_commanded_alpha(nominal):
    t = nominal.clean["time_s"].to_numpy()
    alpha0 = np.degrees(nominal.clean["alpha_rad"].to_numpy())
    trim = np.degrees(fly("dtft1", seed=3, hardships=["trim_change"]).clean["alpha_rad"].to_numpy())
    before, after = (t > 20) & (t < 30.5), (t > 35) & (t < 38.5)
    assert np.max(np.abs(trim[before] - alpha0[before])) < 1e-9      # the same flight until the change
    assert np.mean(trim[after] - alpha0[after]) == pytest.approx(1.5, abs=0.3)
    drift = fly("dtft1", seed=3, hardships=["speed_drift:rate_deg_s=0.1,start_s=20"]).clean
    assert np.mean(np.degrees(drift["alpha_rad"][(t > 36) & (t < 38.5)]) - alpha0[(t > 36) & (t < 38.5)]) \
        == pytest.approx(0.1 * 17.2, abs=0.4)
    late = t > 38.0
    assert np.max(drift["mach"][late]) < np.max(nominal.clean["mach"][late]) - 0.005   # slower


def test_open_lateral_loops_hold_aileron_and_rudder_and_the_motion_goes_on():
    flight = fly("dtft1", ["turbulence=1"], seed=3, hardships=["lateral_free=20"])
    c = flight.clean
    held = (c["time_s"] > 20.5) & (c["time_s"] < 38.5)
    aileron = c["elevon_left_rad"] - c["elevon_right_rad"]
    assert np.ptp(aileron[held]) < 1e-9 and np.ptp(c["rudder_rad"][held]) < 1e-9
    # small lateral oscillations (a tenth of a degree of sideslip, about a degree per second of roll rate)
    assert 0.02 < np.degrees(np.std(c["beta_rad"][held])) < 0.5 and 0.1 < np.degrees(np.std(c["p_rad_s"][held])) < 3


def test_hardship_specs_parse_and_bad_ones_are_named():
    from aerosim.world.hardships import HardshipSet

    assert HardshipSet.from_specs(["late_start=12", "trim_change:time_s=30"]).as_dict() == {
        "late_start": {"start_s": 12.0}, "trim_change": {"dalpha_deg": 1.5, "time_s": 30.0, "ramp_s": 1.5}}
    with pytest.raises(AerosimError, match="unknown hardship 'no_radar'"):
        HardshipSet.from_specs(["no_radar"])
    with pytest.raises(AerosimError, match="hardship 'late_start' has no parameter 'at'"):
        HardshipSet.from_specs(["late_start:at=3"])
    with pytest.raises(AerosimError, match="given twice"):
        HardshipSet.from_specs(["no_gps", "no_gps"])
    with pytest.raises(AerosimError, match="late_start: start_s = 70 s leaves less than 1 s of the record"):
        HardshipSet.from_specs(["late_start=70"]).record(pd.DataFrame({"time_s": np.arange(0.0, 60.01, 0.01)}))

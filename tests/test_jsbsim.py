"""FTB1 in JSBSim: generated XML, the callback coupling, the simulator, their signs and failures."""

from __future__ import annotations

import copy
import math
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from aerosim.aero import StructuredAeroModel
from aerosim.errors import JSBSimError, ParameterError, VehicleError
from aerosim.flightdata import read_initial_conditions
from aerosim.jsbsim.build import write_aircraft
from aerosim.jsbsim.loader import check_loads_in_subprocess, load_fdm
from aerosim.jsbsim.simulator import SimulationError, Simulator
from aerosim.jsbsim.units import FT, LBF, PSF
from aerosim.jsbsim.validate import probe
from aerosim.jsbsim.xmlwriter import generate
from aerosim.params import ParameterSet
from aerosim.vehicle import Vehicle

from conftest import FTB1, ROOT

SCENARIO = FTB1 / "scenarios"


def _vehicle_with(**mass) -> Vehicle:
    data = tomllib.loads((FTB1 / "vehicle.toml").read_text())
    data = copy.deepcopy(data)
    data["mass"].update(mass)
    return Vehicle.from_dict(data, "test vehicle")


def _one_gain(gain: str, value: float = 1.0) -> ParameterSet:
    """A set whose only non-zero gain is ``gain`` = value at every Mach (neutral shape)."""
    return ParameterSet.zeros(name=f"only {gain}").set_gain(gain, F0=value, Fsup=value)


def _probe_one(tmp_path, vehicle, params, **state):
    built = write_aircraft(vehicle, params, "analytic", tmp_path / "ac")
    s = {"h_m": 10000.0, "mach": 0.7, "alpha_rad": 0.0, "beta_rad": 0.0, "theta_rad": 0.0,
         "phi_rad": 0.0, "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0, "surfaces": {}}
    s.update(state)
    return probe(built.path, [s])[0]


# --------------------------------------------------------------------------- generated files
@pytest.mark.parametrize("which", ["preflight", "random"])
def test_analytic_xml_matches_numpy_to_1e9(tmp_path, vehicle, preflight, random_params, which):
    params = preflight if which == "preflight" else random_params
    built = write_aircraft(vehicle, params, "analytic", tmp_path)
    r = built.report
    assert r.passed, r.failures
    assert r.max_rel_coeff_error <= 1e-9
    assert r.max_rel_force_error <= 1e-9 and r.max_rel_input_error <= 1e-12
    if which == "random":
        assert len(built.generated.active_gains) == 93


def test_every_form_of_an_analytic_gain_matches_numpy(tmp_path, vehicle):
    """Each way the writer shortens Eq. 16 (MachPieces.gain), one gain per form, to 1e-9."""
    forms = {"CL.F_uw": dict(F0=2.0, Fsup=2.0),                                      # a number
             "CL.F_uu": dict(F0=0.05, Fsup=0.02, h=6.0),                             # F0 + (Fsup - F0) Hsup
             "CL.F_e1": dict(F0=1.5, Fsup=1.1, m=1.2, eps=2.0, xi=5.8, g2=0.05, y2=6.0, h=6.0),
             "Cm.F_uw": dict(F0=-0.3, Fsup=-0.2, m=0.5, eps=0.6, h1=0.3, h2=0.1, xi=2.7, g1=0.7, y1=0.0,
                             g2=0.4, y2=2.0, h=9.0),                                  # the general form
             "Cm.F_e1": dict(F0=-1.2, Fsup=-0.9, g1=-0.4, y1=1.5, h=4.0),            # Fsup (1 + g1 M^y1)
             "CD.F_uu": dict(F0=0.06, m=2.8, eps=1.2, xi=12.0, h=36.0),              # subsonic part only
             "CD.F_ww": dict(Fsup=4.0, g1=1.0, y1=1.0, g2=1.8, y2=0.9, h=12.0)}      # supersonic part only
    params = ParameterSet.zeros(name="every gain form")
    for gain, values in forms.items():
        params.set_gain(gain, **values)
    built = write_aircraft(vehicle, params, "analytic", tmp_path)
    assert built.report.passed, built.report.failures
    assert built.report.max_rel_coeff_error <= 1e-9
    assert sorted(built.generated.active_gains) == sorted(forms)


def _evaluate(e, props: dict) -> float:
    """The function-language subset the writer emits, evaluated in Python."""
    args = [_evaluate(c, props) for c in e]
    if e.tag == "value":
        return float(e.text)
    if e.tag == "property":
        return props[e.text]
    if e.tag == "product":
        return math.prod(args)
    if e.tag == "sum":
        return math.fsum(args)
    if e.tag == "difference":
        return args[0] - math.fsum(args[1:])
    if e.tag == "quotient":
        return args[0] / args[1]
    return {"sqrt": math.sqrt, "exp": math.exp}[e.tag](*args)


def test_flattened_expressions_equal_the_written_ones():
    """xmlwriter._flatten (nested products and sums merged, numbers folded, k x e as e / (1/k),
    sums as differences) changes the operations, not the value."""
    from aerosim.jsbsim.xmlwriter import OP, P, V, _flatten

    rng = np.random.default_rng(7)
    props = {f"p{i}": float(rng.uniform(0.5, 2.0)) for i in range(4)}

    def tree(depth: int):
        if depth == 0 or rng.random() < 0.25:
            return V(float(rng.uniform(-3, 3))) if rng.random() < 0.4 else P(f"p{rng.integers(4)}")
        op = str(rng.choice(["product", "sum", "sum", "product", "quotient", "sqrt"]))
        if op == "sqrt":
            return OP("sqrt", OP("sum", V(4.0), OP("product", P("p0"), P("p0"))))
        if op == "quotient":
            return OP("quotient", tree(depth - 1), OP("sum", V(5.0), P("p1")))
        return OP(op, *[tree(depth - 1) for _ in range(int(rng.integers(2, 4)))])

    changed = 0
    for _ in range(300):
        e = tree(4)
        before = ET.tostring(e)
        expected = _evaluate(e, props)
        flat = _flatten(ET.fromstring(before))
        changed += ET.tostring(flat) != before
        assert _evaluate(flat, props) == pytest.approx(expected, rel=1e-12, abs=1e-12)
        for node in flat.iter():
            assert not (node.tag in ("product", "sum") and any(c.tag == node.tag for c in node))
            assert not (node.tag in ("product", "sum") and sum(c.tag == "value" for c in node) > 1)
    assert changed > 200


def test_a_gain_constant_within_the_bound_is_a_number_not_a_table(tmp_path, vehicle):
    params = ParameterSet.zeros(name="two gains").set_gain("CL.F_uw", F0=2.0, Fsup=2.0 * (1 + 1e-6))
    params.set_gain("Cm.F_uw", F0=-0.3, Fsup=-0.2, h=6.0)
    built = write_aircraft(vehicle, params, "tabulated", tmp_path, tol=1e-4)
    tabs = built.generated.tabulation
    assert tabs["CL.F_uw"].mach.size == 1 and tabs["CL.F_uw"].max_abs_error <= 1e-4 * tabs["CL.F_uw"].scale
    assert tabs["Cm.F_uw"].mach.size > 2
    assert built.generated.xml.count("<tableData>") == 1   # Cm's table alone
    assert built.report.passed, built.report.failures


def test_tabulated_xml_within_its_stated_bound(tmp_path, vehicle, random_params):
    built = write_aircraft(vehicle, random_params, "tabulated", tmp_path, tol=1e-3)
    s = built.summary()
    assert built.report.passed, built.report.failures
    assert s["max_table_error_rel"] <= 1e-3          # measured on a dense Mach grid
    assert 0 < built.report.max_error_over_bound <= 1.1
    assert built.report.max_rel_coeff_error < 1e-2   # and the tables are not exact


def test_callback_file_scales_coefficients_like_eq9(tmp_path, vehicle, random_params):
    built = write_aircraft(vehicle, random_params, "callback", tmp_path)
    assert built.report.passed and built.report.max_rel_force_error <= 1e-9
    assert "aerosim/gain/" not in built.path.read_text()


_NUMBER = r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?"


def _text_and_numbers(xml: str) -> tuple[list[str], np.ndarray]:
    import re

    return re.split(_NUMBER, xml), np.array([float(x) for x in re.findall(_NUMBER, xml)])


def test_shipped_aircraft_files_regenerate(vehicle, preflight):
    """The shipped files are what the writer makes of the shipped preflight set: the same text and
    the same numbers to 1e-12 (relative). Not byte for byte: numpy's transcendental functions may
    change their last bit between releases (numpy 2.4.6 moved 6 tabulated values by 1-2 ulp)."""
    for mode, name in (("analytic", "ftb1"), ("tabulated", "ftb1_tabulated"), ("callback", "ftb1_callback")):
        shipped = _text_and_numbers((FTB1 / "jsbsim" / f"{name}.xml").read_text(encoding="utf-8"))
        made = _text_and_numbers(generate(vehicle, preflight, mode).xml)
        stale = f"{name}.xml is stale: run python scripts/build_ftb1_jsbsim.py"
        assert made[0] == shipped[0] and made[1].shape == shipped[1].shape, stale
        np.testing.assert_allclose(made[1], shipped[1], rtol=1e-12, atol=1e-300, err_msg=stale)


def test_the_regeneration_check_sees_a_changed_number(vehicle, preflight):
    import re

    text = (FTB1 / "jsbsim" / "ftb1_tabulated.xml").read_text(encoding="utf-8")
    i = text.index("<tableData>")
    number = re.compile(r"-?\d\.\d{9}").search(text, text.index("\n", text.index("\n", i) + 1))
    digit = "1" if number.group()[-1] != "1" else "2"   # the 10th significant digit of a table value
    changed = text[:number.end() - 1] + digit + text[number.end():]
    a, b = _text_and_numbers(text), _text_and_numbers(changed)
    assert a[0] == b[0] and not np.allclose(a[1], b[1], rtol=1e-12, atol=1e-300)


def test_generated_xml_uses_only_whitelisted_operations(vehicle, random_params):
    import xml.etree.ElementTree as ET

    allowed = {"property", "value", "sum", "product", "difference", "quotient", "pow", "exp", "ln", "sqrt",
               "min", "max", "abs", "cos", "sin", "table", "independentVar", "tableData", "description"}
    for mode in ("analytic", "tabulated"):
        root = ET.fromstring(generate(vehicle, random_params, mode, tol=1e-2).xml)
        for f in root.iter("function"):
            ops = {e.tag for e in f.iter()} - {"function"}
            assert ops <= allowed, ops - allowed


# --------------------------------------------------------------------------- signs by hand
def test_side_force_positive_beta_pushes_left(tmp_path, vehicle):
    # Eq. 9: C_S positive towards -y. A gain C_S = 1 * cos(a) sin(b) cos(b) at beta > 0 pushes left.
    beta = math.radians(5.0)
    row = _probe_one(tmp_path, vehicle, _one_gain("CS.F_uv"), beta_rad=beta)
    qs = row["raw"]["aero/qbar-psf"] * vehicle.area_m2 / FT**2
    cs = math.sin(beta) * math.cos(beta)
    assert row["coeff"]["CS"] == pytest.approx(cs, rel=1e-12)
    # F_y(body) = -qbar S (sin b C_D + cos b C_S) with C_D = 0
    assert row["raw"]["forces/fby-aero-lbs"] == pytest.approx(-qs * math.cos(beta) * cs, rel=1e-9)
    assert row["raw"]["forces/fby-aero-lbs"] < 0


def test_roll_and_yaw_moments_are_qbar_s_l_times_coefficient(tmp_path, vehicle):
    params = _one_gain("Cl.F_uv", 0.01)
    params.set_gain("Cn.F_uv", F0=-0.02, Fsup=-0.02)
    beta = math.radians(4.0)
    row = _probe_one(tmp_path, vehicle, params, beta_rad=beta)
    qsl = row["raw"]["aero/qbar-psf"] * vehicle.area_m2 / FT**2 * vehicle.length_m / FT
    b = math.sin(beta) * math.cos(beta)  # basis uv at alpha = 0
    assert row["raw"]["moments/l-aero-lbsft"] == pytest.approx(0.01 * b * qsl, rel=1e-9)
    assert row["raw"]["moments/n-aero-lbsft"] == pytest.approx(-0.02 * b * qsl, rel=1e-9)


def test_moment_transfer_from_reference_point_to_cg(tmp_path):
    # CG 0.5 m aft of the MRP: lift acting at the MRP, ahead of the CG, pitches the nose up.
    veh = _vehicle_with(cg_m=[5.5, 0.0, 0.0])
    row = _probe_one(tmp_path, veh, _one_gain("CL.F_uu", 0.5))
    qs = row["raw"]["aero/qbar-psf"] * veh.area_m2 / FT**2
    assert row["raw"]["forces/fbz-aero-lbs"] == pytest.approx(-0.5 * qs, rel=1e-9)
    assert row["raw"]["moments/m-aero-lbsft"] == pytest.approx(0.5 * qs * 0.5 / FT, rel=1e-9)
    # and the pitching moment coefficient itself is about the MRP: it adds without transfer
    row = _probe_one(tmp_path, veh, _one_gain("Cm.F_uu", -0.03))
    qsl = row["raw"]["aero/qbar-psf"] * veh.area_m2 / FT**2 * veh.length_m / FT
    assert row["raw"]["moments/m-aero-lbsft"] == pytest.approx(-0.03 * qsl, rel=1e-9)


def _zero_aero_sim(tmp_path, vehicle) -> Simulator:
    built = write_aircraft(vehicle, ParameterSet.zeros(), "analytic", tmp_path, validate=False)
    return Simulator(built.path, vehicle, check_load=False)


def test_ixz_couples_a_pure_roll_moment_into_yaw(tmp_path, vehicle):
    sim = _zero_aero_sim(tmp_path, vehicle)
    ext = pd.DataFrame({"time_s": [0.0, 1.0], "mx_nm": [1000.0, 1000.0]})
    sim.run({"h_m": 10000.0, "mach": 0.5, "alpha_rad": 0.0, "theta_rad": 0.0}, 0.005, external=ext)
    det = vehicle.ixx_kg_m2 * vehicle.izz_kg_m2 - vehicle.ixz_kg_m2**2
    pdot = sim.fdm["accelerations/pdot-rad_sec2"]
    rdot = sim.fdm["accelerations/rdot-rad_sec2"]
    assert pdot == pytest.approx(1000.0 * vehicle.izz_kg_m2 / det, rel=1e-4)
    assert rdot == pytest.approx(1000.0 * vehicle.ixz_kg_m2 / det, rel=1e-3)  # Ixz > 0: r-dot > 0


def test_external_force_is_body_axis_newtons(tmp_path, vehicle):
    sim = _zero_aero_sim(tmp_path, vehicle)
    ext = pd.DataFrame({"time_s": [0.0, 1.0], "fx_n": [-2500.0, -2500.0], "fy_n": [500.0, 500.0]})
    res = sim.run({"h_m": 10000.0, "mach": 0.5, "alpha_rad": 0.0, "theta_rad": 0.0}, 0.02, external=ext)
    f = res.data.frame
    # 1e-7: JSBSim turns lbm into slug with its own rounded g (32.174049 ft/s^2), not the exact one
    assert f["ax_m_s2"].iloc[-1] == pytest.approx(-2500.0 / vehicle.mass_kg, rel=1e-7)
    assert f["ay_m_s2"].iloc[-1] == pytest.approx(500.0 / vehicle.mass_kg, rel=1e-7)


def test_elevon_mixing_and_actuator(tmp_path, vehicle):
    sim = _zero_aero_sim(tmp_path, vehicle)
    t = np.array([0.0, 0.999, 1.0, 3.0])
    step = np.radians([0.0, 0.0, 10.0, 10.0])
    surf = pd.DataFrame({"time_s": t, "elevon_left_rad": step, "elevon_right_rad": -step})
    res = sim.run({"h_m": 10000.0, "mach": 0.5, "alpha_rad": 0.0, "theta_rad": 0.0}, 2.0, surf,
                  surface_input="command")
    f = res.data.frame
    assert np.allclose(f["de_rad"], 0.0, atol=1e-15)
    assert np.allclose(f["da_rad"], -f["elevon_left_rad"])  # da = (R - L)/2
    # 100 deg/s rate limit: 10 deg takes >= 0.1 s; first-order lag tau = 0.05 s after that
    at = lambda s: float(np.interp(s, f["time_s"], f["elevon_left_rad"]))  # noqa: E731
    rate = np.diff(f["elevon_left_rad"]) / np.diff(f["time_s"])
    assert np.max(rate) == pytest.approx(np.radians(100.0), rel=1e-9)
    assert at(1.05) < np.radians(5.6)
    assert np.radians(9.9) < at(2.0) <= np.radians(10.0) + 1e-12


# --------------------------------------------------------------------------- runs
def test_doublet_run_xml_and_callback_agree(tmp_path, vehicle, preflight):
    """20 s of open-loop doublets: XML-analytic and callback agree (1e-6 rad alpha, 1e-3 m h)."""
    surf = pd.read_csv(SCENARIO / "doublets.csv")
    ic = read_initial_conditions(SCENARIO / "doublets_ic.toml")
    model = StructuredAeroModel(preflight)
    runs = {}
    for mode in ("analytic", "callback"):
        built = write_aircraft(vehicle, preflight, mode, tmp_path / mode)
        sim = Simulator(built.path, vehicle, model=model, check_load=False)
        runs[mode] = sim.run(ic, 20.0, surf, surface_input="command")
    a, c = runs["analytic"].data.frame, runs["callback"].data.frame
    assert runs["analytic"].stop_reason == runs["callback"].stop_reason == "end_time"
    assert len(a) == len(c) == 4001
    assert np.max(np.abs(a["alpha_rad"] - c["alpha_rad"])) < 1e-6
    assert np.max(np.abs(a["h_m"] - c["h_m"])) < 1e-3
    assert np.max(np.abs(a["CL"] - c["CL"])) < 1e-9 * np.max(np.abs(a["CL"]))
    assert np.max(np.abs(a["alphadot_rad_s"] - c["alphadot_rad_s"])) < 1e-6
    # the doublets did move the vehicle, and the recorded coefficients are the numpy model's
    assert np.ptp(a["alpha_rad"]) > np.radians(2.0)
    from aerosim.aero import AeroState

    row = a.iloc[1234]
    v, L = row["tas_m_s"], vehicle.length_m
    assert row["CL"] == pytest.approx(model.coefficients_one(
        row["mach"], row["alpha_rad"], row["beta_rad"], row["p_rad_s"] * L / v, row["q_rad_s"] * L / v,
        row["r_rad_s"] * L / v, row["alphadot_rad_s"] * L / v, row["betadot_rad_s"] * L / v,
        row["de_rad"], row["da_rad"], row["dr_rad"])[2], rel=1e-6)  # p, q, r body ~ air-relative
    assert AeroState  # imported for the reader: the states above are AeroState fields


def test_tabulated_run_stays_close_to_analytic(tmp_path, vehicle, preflight):
    surf = pd.read_csv(SCENARIO / "doublets.csv")
    ic = read_initial_conditions(SCENARIO / "doublets_ic.toml")
    out = {}
    for mode in ("analytic", "tabulated"):
        built = write_aircraft(vehicle, preflight, mode, tmp_path / mode)
        out[mode] = Simulator(built.path, vehicle, check_load=False).run(ic, 5.0, surf).data.frame
    assert np.max(np.abs(out["analytic"]["alpha_rad"] - out["tabulated"]["alpha_rad"])) < 1e-3


def test_initial_conditions_are_checked(tmp_path, vehicle):
    sim = _zero_aero_sim(tmp_path, vehicle)
    ic = {"h_m": 12000.0, "mach": 0.9, "alpha_rad": 0.1, "beta_rad": -0.02, "phi_rad": 0.3,
          "theta_rad": -0.2, "psi_rad": 1.0, "p_rad_s": 0.1, "q_rad_s": -0.05, "r_rad_s": 0.02}
    res = sim.run(ic, 0.005)
    row = res.data.frame.iloc[0]
    for k, v in ic.items():
        assert row[k] == pytest.approx(v, abs=1e-6), k
    with pytest.raises(JSBSimError, match="'theta_rad' missing"):
        sim.run({"h_m": 1000.0, "mach": 0.5, "alpha_rad": 0.0}, 1.0)


@pytest.mark.parametrize("terrain_m", [0.0, 60.0])
def test_ground_contact_stops_the_run(tmp_path, vehicle, terrain_m):
    """The run stops on the first step below ground, by JSBSim's own height above ground (read
    every step in a bare loop here), with every step recorded or only a few."""
    sim = _zero_aero_sim(tmp_path, vehicle)
    ic = {"h_m": 200.0, "mach": 0.3, "alpha_rad": 0.0, "theta_rad": math.radians(-60)}
    sim.fdm["position/terrain-elevation-asl-ft"] = terrain_m / 0.3048
    res = sim.run(ic, 30.0)
    assert res.stop_reason == "ground"
    assert res.data["h_agl_m"][-1] < 0 < res.data["h_agl_m"][-2]
    assert res.data.time_s[-1] < 5.0
    sparse = sim.run(ic, 30.0, record_times=np.arange(0.0, 30.0, 0.5))
    assert sparse.stop_reason == "ground" and sparse.steps == res.steps
    assert sparse.data["h_agl_m"][-1] == res.data["h_agl_m"][-1]
    sim.set_initial_conditions(ic)
    steps = 0
    while sim.fdm["position/h-agl-ft"] >= 0.0:
        sim.fdm.run()
        steps += 1
    assert steps == res.steps


def test_divergence_raises_with_time_and_last_finite_state(tmp_path, vehicle):
    params = _one_gain("Cm.F_uw", 40.0)  # violently unstable in pitch
    built = write_aircraft(vehicle, params, "analytic", tmp_path)
    sim = Simulator(built.path, vehicle, check_load=False)
    with pytest.raises(SimulationError, match=r"diverged at t = .* last finite state: time_s=") as exc:
        sim.run({"h_m": 10000.0, "mach": 0.8, "alpha_rad": 0.05, "theta_rad": 0.0}, 20.0)
    assert exc.value.partial is not None and len(exc.value.partial.frame) > 10


def test_a_record_at_the_sample_times_interpolates_like_a_record_of_every_step(tmp_path, vehicle, preflight):
    """``record_times``: the run records only the steps the sampler brackets, and interpolation
    at those times gives the full record's values (to JSBSim's own run-to-run repeatability,
    measured here by flying the same run twice)."""
    surf = pd.read_csv(SCENARIO / "doublets.csv")
    ic = read_initial_conditions(SCENARIO / "doublets_ic.toml")
    built = write_aircraft(vehicle, preflight, "tabulated", tmp_path)
    sim = Simulator(built.path, vehicle, dt=1 / 120, check_load=False)
    for times in (np.arange(0.0, 6.0, 0.05),                 # on the step grid: one row each
                  np.arange(0.003, 6.0, 0.1) + 1e-4):       # between steps: the two around each
        full, full_again = (sim.run(ic, 6.0, surf, surface_input="command").data.frame for _ in range(2))
        part = sim.run(ic, 6.0, surf, surface_input="command", record_times=times)
        sparse = part.data.frame
        assert part.steps == 720 and len(sparse) < 0.3 * len(full)
        assert len(sparse) <= 2 * times.size + 2
        for c in ("alpha_rad", "q_rad_s", "theta_rad", "az_m_s2", "mach"):
            at = np.interp(times, full["time_s"], full[c])
            repeat = np.max(np.abs(np.interp(times, full_again["time_s"], full_again[c]) - at))
            gap = np.max(np.abs(np.interp(times, sparse["time_s"], sparse[c]) - at))
            assert gap <= max(10 * repeat, 1e-12 * np.max(np.abs(at))), c
        # against a wrong scheme (every 6th step, whatever the times): far off between the steps
        coarse = full.iloc[::6]
        wrong = np.max(np.abs(np.interp(times, coarse["time_s"], coarse["q_rad_s"])
                              - np.interp(times, full["time_s"], full["q_rad_s"])))
        assert wrong > 1e-9 or times[0] == 0.0


def test_run_time_increments_add_their_linear_terms_to_each_coefficient(tmp_path, vehicle, preflight):
    """``increments=True``: with random gains on every (coefficient, state), the coefficients JSBSim
    records equal the numpy model's at the recorded states plus sum_s k_(C,s) x_s (Eq. 10 rates;
    the Gaussian of Mach at its run-time centre and width; the moments' body-axis force states
    from the recorded force coefficients; the lag of alpha stepped along the recorded alpha; alpha
    above a run-time edge and its square, all written here in numpy); with the gains at 0 the file
    is the model's."""
    from aerosim.catalog import COEFFICIENTS
    from aerosim.jsbsim.xmlwriter import (ALPHA_EDGE, ALPHA_LAG_LENGTHS, ALPHA_LAG_PREVIOUS, INCREMENT_STATES,
                                          MACH_PEAK_CENTRE, MACH_PEAK_WIDTH, increment_prop)

    surf = pd.read_csv(SCENARIO / "doublets.csv")
    surf = surf.assign(rudder_rad=0.02 * np.sin(surf["time_s"]))
    ic = read_initial_conditions(SCENARIO / "doublets_ic.toml")
    built = write_aircraft(vehicle, preflight, "analytic", tmp_path, increments=True)
    sim = Simulator(built.path, vehicle, dt=1 / 120, check_load=False)
    rng = np.random.default_rng(3)
    forces = ("cx", "cy", "cz")
    gains = {(c, st): float(rng.normal(0.0, 0.01)) if not (st in forces and c in ("CD", "CS", "CL")) else 0.0
             for c in COEFFICIENTS for st in INCREMENT_STATES}
    for (c, st), k in gains.items():
        if k:
            sim.fdm[increment_prop(c, st)] = k
    sim.fdm[MACH_PEAK_CENTRE], sim.fdm[MACH_PEAK_WIDTH], sim.fdm[ALPHA_LAG_LENGTHS] = 0.9, 0.35, 2.5
    sim.fdm[ALPHA_LAG_PREVIOUS] = ic["alpha_rad"]
    edge = ic["alpha_rad"] + 0.1   # (the random gains pitch the vehicle up by 0.4 rad in the 2 s)
    sim.fdm[ALPHA_EDGE] = edge
    every = sim.run(ic, 2.0, surf).data.frame
    lag = np.empty(len(every))
    a_all, v_all = every["alpha_rad"].to_numpy(), every["tas_m_s"].to_numpy()
    lag[0] = ic["alpha_rad"]
    for k in range(1, lag.size):
        tau = max(2.5 * vehicle.length_m / v_all[k], 1e-4)
        lag[k] = lag[k - 1] + (a_all[k] - lag[k - 1]) * sim.dt / (tau + sim.dt)
    f = every.iloc[1::20]
    model = StructuredAeroModel(preflight)
    L, v = vehicle.length_m, f["tas_m_s"].to_numpy()
    x = {"one": np.ones(len(f)), "alpha": f["alpha_rad"].to_numpy(), "beta": f["beta_rad"].to_numpy(),
         "phat": f["p_rad_s"].to_numpy() * L / v, "qhat": f["q_rad_s"].to_numpy() * L / v,
         "rhat": f["r_rad_s"].to_numpy() * L / v, "adothat": f["alphadot_rad_s"].to_numpy() * L / v,
         "bdothat": f["betadot_rad_s"].to_numpy() * L / v, "de": f["de_rad"].to_numpy(),
         "da": f["da_rad"].to_numpy(), "dr": f["dr_rad"].to_numpy()}
    a, b, m = f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy(), f["mach"].to_numpy()
    x["mach_peak"] = a * np.exp(-0.5 * ((m - 0.9) / 0.35) ** 2)
    x["alpha_lag"] = lag[1::20] - a
    assert np.ptp(x["alpha_lag"]) > 1e-4
    x["alpha_above"] = np.maximum(a - edge, 0.0)
    x["alpha_above2"] = x["alpha_above"] ** 2
    assert np.ptp(x["alpha_above"]) > 1e-3 and np.mean(x["alpha_above"] == 0.0) > 0.2   # both sides of the edge
    CD, CS, CL = (f[c].to_numpy() for c in ("CD", "CS", "CL"))
    x["cx"] = -(np.cos(a) * np.cos(b) * CD - np.cos(a) * np.sin(b) * CS - np.sin(a) * CL)
    x["cy"] = -(np.sin(b) * CD + np.cos(b) * CS)
    x["cz"] = -(np.sin(a) * np.cos(b) * CD - np.sin(a) * np.sin(b) * CS + np.cos(a) * CL)
    assert set(x) == set(INCREMENT_STATES)
    assert np.ptp(x["dr"]) > 0.01 and np.ptp(x["qhat"]) > 1e-4 and np.ptp(x["mach_peak"]) > 1e-3
    for i, (_, row) in enumerate(f.iterrows()):
        own = model.coefficients_one(row["mach"], row["alpha_rad"], row["beta_rad"], x["phat"][i], x["qhat"][i],
                                     x["rhat"][i], x["adothat"][i], x["bdothat"][i], row["de_rad"], row["da_rad"],
                                     row["dr_rad"])
        for j, c in enumerate(COEFFICIENTS):
            added = sum(gains[c, st] * x[st][i] for st in INCREMENT_STATES)
            assert row[c] == pytest.approx(own[j] + added, rel=1e-7, abs=1e-9), (c, i)
    plain = generate(vehicle, preflight, "analytic").xml
    assert "aerosim/increment" not in plain and "aerosim/increment" in built.generated.xml


def test_a_sparse_record_still_catches_a_divergence_where_it_happens(tmp_path, vehicle):
    params = _one_gain("Cm.F_uw", 40.0)
    built = write_aircraft(vehicle, params, "analytic", tmp_path)
    sim = Simulator(built.path, vehicle, check_load=False)
    ic = {"h_m": 10000.0, "mach": 0.8, "alpha_rad": 0.05, "theta_rad": 0.0}
    with pytest.raises(SimulationError) as dense:
        sim.run(ic, 20.0)
    with pytest.raises(SimulationError) as sparse:
        sim.run(ic, 20.0, record_times=np.arange(0.0, 20.0, 1.0))
    assert sparse.value.time_s == pytest.approx(dense.value.time_s)
    assert dense.value.time_s == pytest.approx(dense.value.partial.frame["time_s"].iloc[-1] + sim.dt)
    assert len(sparse.value.partial.frame) < len(dense.value.partial.frame)


def test_bad_surface_history_is_named(tmp_path, vehicle):
    sim = _zero_aero_sim(tmp_path, vehicle)
    ic = {"h_m": 10000.0, "mach": 0.5, "alpha_rad": 0.0, "theta_rad": 0.0}
    with pytest.raises(JSBSimError, match="unknown column.*elevon_lft_rad"):
        sim.run(ic, 1.0, pd.DataFrame({"time_s": [0, 1], "elevon_lft_rad": [0, 0]}))
    with pytest.raises(JSBSimError, match="'rudder_rad' not finite at row 1"):
        sim.run(ic, 1.0, pd.DataFrame({"time_s": [0, 1], "rudder_rad": [0, np.nan]}))


# --------------------------------------------------------------------------- refusals and failures
def test_bad_parameter_set_is_refused_before_any_load(tmp_path, vehicle, preflight):
    bad = preflight.copy().set("CL.F_uw.xi", -1.0)
    with pytest.raises(ParameterError, match=r"CL\.F_uw.*xi"):
        write_aircraft(vehicle, bad, "analytic", tmp_path / "out")
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_bad_vehicle_file_is_refused_naming_the_field(tmp_path):
    data = tomllib.loads((FTB1 / "vehicle.toml").read_text())
    del data["mass"]["iyy_kg_m2"]
    with pytest.raises(VehicleError, match="iyy_kg_m2"):
        Vehicle.from_dict(data, "bad.toml")


def test_jsbsim_load_failure_is_an_exception_with_its_message(tmp_path):
    broken = tmp_path / "broken.xml"
    broken.write_text('<?xml version="1.0"?>\n<fdm_config name="broken"><metrics>\n')
    with pytest.raises(JSBSimError, match="broken.xml"):
        check_loads_in_subprocess(broken)
    with pytest.raises(JSBSimError, match="broken.xml"):
        load_fdm(broken, 0.01)


def test_jsbsim_crash_in_child_does_not_kill_the_caller(tmp_path, vehicle, preflight):
    # JSBSim segfaults on an unknown operation alone in a function (../shared/notes/jsbsim.md)
    xml = generate(vehicle, preflight, "analytic").xml
    marker = '<function name="aerosim/state/p-hat"'
    crash = xml.replace(marker, '<function name="aerosim/test/crash"><tanh><value>1.0</value></tanh>'
                                '</function>\n    ' + marker, 1)
    path = tmp_path / "crash.xml"
    path.write_text(crash)
    with pytest.raises(JSBSimError, match="crash.xml"):
        check_loads_in_subprocess(path)


def test_no_output_element_or_propulsion_in_generated_files(vehicle, preflight):
    import xml.etree.ElementTree as ET

    root = ET.fromstring(generate(vehicle, preflight, "analytic").xml)
    tags = [e.tag for e in root]
    assert "output" not in tags and "propulsion" not in tags
    assert "ground_reactions" in tags and len(root.find("ground_reactions")) == 0


def test_build_scripts_reproduce_shipped_scenario():
    import importlib.util

    spec = importlib.util.spec_from_file_location("build_doublets", SCENARIO / "build_doublets.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    csv, ic = mod.build()
    assert csv == (SCENARIO / "doublets.csv").read_text()
    assert ic == (SCENARIO / "doublets_ic.toml").read_text()
    assert ROOT.joinpath("scripts", "build_ftb1_jsbsim.py").is_file()


def test_units_are_exact():
    assert LBF == pytest.approx(4.4482216152605, rel=1e-15)
    assert PSF == pytest.approx(47.880258980336, rel=1e-13)

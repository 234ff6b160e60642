"""Additional control inputs (issue 24, item 3): a trim stabiliser with its own gains.

A c172 copy gets an all-moving trim stabiliser (``[inputs.stabiliser]`` acting on C_L and C_m),
not mixed into delta_e. The model's input term is checked against a plain numpy formula of Eq. 16,
its Jacobian against finite differences, its JSBSim forms (analytic, tabulated, callback) against
the numpy model by the probe, and the whole chain — a synthetic flight in which the stabiliser moves,
import from a recorder's degrees column, output error, replay — against the world's truth.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from aerosim.aero import AeroState, StructuredAeroModel
from aerosim.cli import main
from aerosim.errors import AerosimError, ParameterError, VehicleError
from aerosim.flightdata import FlightData
from aerosim.params import ParameterSet
from aerosim.vehicle import Vehicle

ROOT = Path(__file__).resolve().parents[1]
C172 = ROOT / "aircraft" / "c172"
STABILISER = '''[[surfaces]]
name = "stabiliser"
min_deg = -10.0
max_deg = 5.0
tau_s = 0.1
rate_limit_deg_s = 10.0

[inputs.stabiliser]
coefficients = ["CL", "Cm"]
prior_std = 0.5

'''
#: The prior of the stabiliser's gains (per rad): an all-moving tail's lift and pitching moment.
PRIOR = {"CL.F_stabiliser.F0": (0.35, 0.1), "Cm.F_stabiliser.F0": (-1.1, 0.3)}


def stabiliser_aircraft(dest: Path, extra: str = STABILISER, inputs=None, prior=None) -> Path:
    """A copy of the shipped c172 with a trim stabiliser of its own (``extra`` in vehicle.toml;
    ``inputs`` and ``prior`` the gains its parameter sets hold)."""
    inputs = inputs or {"stabiliser": ("CL", "Cm")}
    shutil.copytree(C172, dest, dirs_exist_ok=True)
    text = (C172 / "vehicle.toml").read_text()
    (dest / "vehicle.toml").write_text(text.replace("[controls.de]", extra + "[controls.de]", 1))
    for name in ("preflight.json", "prior.json"):
        p = ParameterSet.load(C172 / "params" / name).with_inputs(inputs, std=0.0, supersonic=False)
        for n, (v, sd) in (prior or PRIOR).items():
            p.set(n, v, std=sd)
        p.save(dest / "params" / name)
    return dest


@pytest.fixture(scope="module")
def aircraft(tmp_path_factory):
    return stabiliser_aircraft(tmp_path_factory.mktemp("stab") / "c172s")


# --------------------------------------------------------------------------- description
def test_the_vehicle_lists_its_inputs_and_the_catalog_grows_after_the_paper(aircraft):
    v = Vehicle.load(aircraft)
    assert v.inputs == {"stabiliser": ("CL", "Cm")} and v.input_prior_std == {"stabiliser": 0.5}
    assert "stabiliser" not in {s for w in v.mixing.values() for s in w}     # not folded into de
    p = ParameterSet.load(aircraft / "params" / "preflight.json")
    paper = ParameterSet.load(C172 / "params" / "preflight.json")
    assert p.gain_names[:len(paper.gain_names)] == paper.gain_names
    assert p.gain_names[len(paper.gain_names):] == ("CL.F_stabiliser", "Cm.F_stabiliser")
    assert np.array_equal(p.values[:len(paper.gain_names)], paper.values)
    t = p.catalog[-1]
    assert (t.coefficient, t.kind, t.number) == ("Cm", "input", 18)


def test_a_prior_without_the_inputs_gets_them_at_zero_f0_only_for_a_subsonic_vehicle(aircraft):
    v = Vehicle.load(aircraft)
    paper = ParameterSet.load(C172 / "params" / "prior.json")
    p = v.parameters_for(paper)
    assert p.inputs == v.inputs
    assert p.value("Cm.F_stabiliser.F0") == 0.0 and p.free[p.index("Cm.F_stabiliser.F0")]
    assert not p.free[p.index("Cm.F_stabiliser.Fsup")]              # max_mach 0.4: F0 only
    assert p.std[p.index("CL.F_stabiliser.F0")] == 0.5               # the vehicle's prior_std
    assert v.parameters_for(p) is p


@pytest.mark.parametrize("extra, message", [
    ('[inputs.flap]\ncoefficients = ["CL"]\n', "inputs.flap: no such surface"),
    ('[inputs.elevator]\ncoefficients = ["CL"]\n', "also mixed into de"),
    (STABILISER.replace('["CL", "Cm"]', '["CL", "CM"]'), "unknown coefficient 'CM'"),
    (STABILISER.replace('["CL", "Cm"]', '[]'), "non-empty list"),
    (STABILISER.replace("prior_std = 0.5", "prior_std = -1"), "prior_std must be a finite number > 0"),
    (STABILISER.replace("prior_std = 0.5", "gain = 2"), "unknown"),
    (STABILISER.replace('name = "stabiliser"', 'name = "uu"').replace("inputs.stabiliser", "inputs.uu"),
     "would be a gain of the paper's model"),
])
def test_a_bad_inputs_table_is_refused_naming_the_field(tmp_path, extra, message):
    src = (C172 / "vehicle.toml").read_text().replace("[controls.de]", extra + "\n[controls.de]", 1)
    (tmp_path / "vehicle.toml").write_text(src)
    with pytest.raises(VehicleError, match=message):
        Vehicle.load(tmp_path)


def test_a_parameter_set_for_another_catalog_is_refused_with_both_named(aircraft, tmp_path):
    from aerosim.jsbsim.xmlwriter import generate

    v = Vehicle.load(aircraft)
    with pytest.raises(AerosimError, match=r"additional inputs \(none\).*stabiliser \(CL/Cm\)"):
        generate(v, ParameterSet.load(C172 / "params" / "preflight.json"), "analytic")
    data = ParameterSet.load(aircraft / "params" / "preflight.json").to_dict()
    data["gains"]["CL.F_stabilizer"] = data["gains"].pop("CL.F_stabiliser")
    with pytest.raises(ParameterError, match="unknown gain.*CL.F_stabilizer.*did you mean"):
        ParameterSet.from_dict(data, "typo.json")
    data = ParameterSet.load(aircraft / "params" / "preflight.json").to_dict()
    data["inputs"] = {"stabiliser": ["CL", "Cx"]}
    with pytest.raises(ParameterError, match="inputs.stabiliser must list distinct coefficients"):
        ParameterSet.from_dict(data, "bad.json")


# --------------------------------------------------------------------------- the model
def _states(n=200, seed=3):
    rng = np.random.default_rng(seed)
    f = {k: rng.uniform(-0.2, 0.2, n) for k in ("alpha", "beta", "p_hat", "q_hat", "r_hat", "alphadot_hat",
                                                "betadot_hat", "de", "da", "dr")}
    return AeroState(mach=rng.uniform(0.05, 0.4, n), **f, inputs={"stabiliser": rng.uniform(-0.17, 0.09, n)})


def test_the_input_term_is_its_gain_times_the_deflection_against_numpy(aircraft):
    p = ParameterSet.load(aircraft / "params" / "preflight.json")
    p.set("CL.F_stabiliser.Fsup", 0.2)    # both halves of Eq. 16 in play
    model = StructuredAeroModel(p)
    s = _states()
    with_input = model.coefficients(s)
    without = model.coefficients(AeroState(**{k: getattr(s, k) for k in ("mach", "alpha", "beta", "p_hat", "q_hat",
                                                                            "r_hat", "alphadot_hat", "betadot_hat",
                                                                            "de", "da", "dr")}))
    # Eq. 16 with the neutral shape written out: F = F0 H_sub + Fsup (1 - H_sub), H_sub = 1 / (1 + e^{2(M-1)h})
    h_sub = 1.0 / (1.0 + np.exp(2.0 * (s.mach - 1.0) * 10.0))
    d = s.inputs["stabiliser"]
    np.testing.assert_allclose(with_input.CL - without.CL, (0.35 * h_sub + 0.2 * (1 - h_sub)) * d, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(with_input.Cm - without.Cm, -1.1 * h_sub * d, rtol=1e-12, atol=1e-15)
    for c in ("CD", "CS", "Cl", "Cn"):
        np.testing.assert_array_equal(with_input[c], without[c])
    for i in range(0, 200, 37):   # the callback's single-state path
        r = s.row(i)
        one = model.coefficients_one(**{k: v for k, v in r.items() if k != "inputs"},
                                     inputs=(r["inputs"]["stabiliser"],))
        np.testing.assert_allclose(one, with_input.as_array()[i], rtol=1e-12, atol=1e-14)


def test_the_input_gains_jacobian_against_finite_differences(aircraft):
    p = ParameterSet.load(aircraft / "params" / "preflight.json")
    s = _states(50)
    names = ["CL.F_stabiliser.F0", "Cm.F_stabiliser.F0", "CL.F_uw.F0"]
    jac = StructuredAeroModel(p).jacobian(s, names).dense()
    for k, n in enumerate(names):
        h = 1e-6
        up, dn = p.copy().set(n, p.value(n) + h), p.copy().set(n, p.value(n) - h)
        fd = (StructuredAeroModel(up).coefficients(s).as_array() - StructuredAeroModel(dn).coefficients(s).as_array()) / (2 * h)
        np.testing.assert_allclose(jac[:, :, k], fd, rtol=1e-7, atol=1e-10)


@pytest.mark.parametrize("mode", ["analytic", "tabulated", "callback"])
def test_jsbsim_forms_of_the_input_terms_match_numpy(aircraft, tmp_path, mode):
    from aerosim.jsbsim.build import write_aircraft
    from aerosim.jsbsim.validate import validate_aircraft

    v = Vehicle.load(aircraft)
    p = ParameterSet.load(aircraft / "params" / "preflight.json")
    built = write_aircraft(v, None if mode == "callback" else p, mode, tmp_path, validate=False)
    if mode != "callback":
        assert "aerosim/surfaces/stabiliser-pos-rad" in built.generated.xml.split("<aerodynamics>")[1]
    saved = p.save(tmp_path / "p.json")
    report = validate_aircraft(built.path, v, p, built.generated, n_states=24, params_path=saved)
    assert report.passed, report.failures
    # the probe really moved the stabiliser: the same check with its gains zeroed in numpy fails
    q = p.copy().set("Cm.F_stabiliser.F0", 0.0)
    from aerosim.jsbsim.validate import compare, probe, sample_states

    states = sample_states(24, surfaces=tuple(s.name for s in v.surfaces))
    rows = probe(built.path, states, "callback" if mode == "callback" else "xml", saved)
    assert not compare(rows, v, q, mode, built.generated, states).passed


# --------------------------------------------------------------------------- end to end
@pytest.fixture(scope="module")
def flown(aircraft, tmp_path_factory):
    """A longitudinal multistep of the stabiliser c172 (the stabiliser's own doublet at 9.5 s),
    written as a recorder would: the stabiliser in degrees under its own column name."""
    from aerosim.world import fly

    flight = fly("longitudinal", seed=11, aircraft_dir=aircraft, duration_s=22.0)
    out = tmp_path_factory.mktemp("stab-flight")
    m = flight.measured.frame.copy()
    m["STAB_DEG"] = np.degrees(m.pop("stabiliser_rad"))
    m.to_csv(out / "rec.csv", index=False)
    from aerosim.dataimport import canonical_unit

    channels = "\n".join(f'{c} = {{ column = "{c}", unit = "{canonical_unit(c)}" }}'
                         for c in m.columns if c not in ("time_s", "STAB_DEG"))
    (out / "map.toml").write_text(f'[time]\ncolumn = "time_s"\nunit = "s"\n\n[channels]\n{channels}\n'
                                  'stabiliser_rad = { column = "STAB_DEG", unit = "deg" }\n')
    return flight, out


def test_the_stabiliser_is_imported_identified_and_replayed_as_its_own_input(aircraft, flown):
    flight, out = flown
    ac = ["--aircraft", str(aircraft)]
    assert main(["import", str(out / "rec.csv"), "--map", str(out / "map.toml"), "--for", "output-error", *ac,
                 "--out", str(out / "flight")]) == 0
    imported = FlightData.read(out / "flight" / "flight.csv")
    clean = flight.clean
    np.testing.assert_allclose(np.interp(clean["time_s"], imported.time_s, imported["stabiliser_rad"]),
                               clean["stabiliser_rad"], atol=np.radians(0.25))
    assert np.ptp(imported["stabiliser_rad"]) > np.radians(5.0)    # the doublet is there
    assert main(["identify", "flight", str(out / "flight"), *ac, "--params", str(aircraft / "params" / "prior.json"),
                 "--method", "output-error", "--out", str(out / "oe")]) == 0
    est = ParameterSet.load(out / "oe" / "params.json")
    truth = ParameterSet.from_dict(flight.truth["parameters"])
    table = (out / "oe" / "table.md").read_text()
    for n in PRIOR:
        assert n in table                                           # estimated and reported
        assert est.free[est.index(n)]                               # identified
        assert abs(est.value(n) - truth.value(n)) < 0.15 * abs(truth.value(n)), (n, est.value(n), truth.value(n))
    # the replay drives the stabiliser from its channel: with its gains the flight is followed, without
    # them (the effect the model would miss, were it folded nowhere) it is not
    ignored = est.copy().set("CL.F_stabiliser.F0", 0.0).set("Cm.F_stabiliser.F0", 0.0)
    ignored.name = "stabiliser ignored"
    ignored.save(out / "ignored.json")
    assert main(["replay", str(out / "flight"), *ac, "--params", str(out / "oe" / "params.json"),
                 "--params", str(out / "ignored.json"), "--out", str(out / "replay")]) == 0
    metrics = json.loads((out / "replay" / "summary.json").read_text())["metrics"]
    got, without = metrics["oe"]["q_rad_s"]["tic"], metrics["ignored"]["q_rad_s"]["tic"]
    assert got < 0.05 and without > 5 * got, (got, without)


def test_a_record_without_the_stabiliser_channel_is_refused_by_name(aircraft, flown, tmp_path):
    _, out = flown
    frame = FlightData.read(out / "flight" / "flight.csv").frame.drop(columns=["stabiliser_rad"])
    FlightData(frame, {}).to_csv(tmp_path / "flight.csv")
    with pytest.raises(AerosimError, match="stabiliser_rad"):
        from aerosim.replay import replay

        replay(FlightData.read(tmp_path / "flight.csv"), Vehicle.load(aircraft),
               ParameterSet.load(aircraft / "params" / "preflight.json"), 0.0, 10.0)


# --------------------------------------------------------------------------- a fraction of travel
GEAR = '''[[surfaces]]
name = "gear"
position = "fraction"     # 0 retracted .. 1 down, recorded as gear_frac
tau_s = 0.3
rate_limit_per_s = 1.0

[inputs.gear]
coefficients = ["CD", "Cm"]

'''


@pytest.mark.parametrize("extra, message", [
    (GEAR.replace("tau_s = 0.3", "tau_s = 0.3\nmin_deg = 0.0"), "position is a fraction has min, max"),
    (GEAR.replace('"fraction"', '"percent"'), "position must be one of angle, fraction"),
    (GEAR + "# mixed into de\n", "cannot be mixed"),
])
def test_a_bad_fraction_surface_is_refused(tmp_path, extra, message):
    src = (C172 / "vehicle.toml").read_text().replace("[controls.de]", extra + "\n[controls.de]", 1)
    if "# mixed into de" in extra:
        src = src.replace("[controls.de]\nelevator = 1.0", "[controls.de]\nelevator = 1.0\ngear = 1.0", 1)
    (tmp_path / "vehicle.toml").write_text(src)
    with pytest.raises(VehicleError, match=message):
        Vehicle.load(tmp_path)


def test_a_gear_measured_as_a_fraction_is_imported_and_replayed_as_an_input(tmp_path):
    """A landing gear cycled out and back in (0 -> 1 -> 0) between the elevator inputs: recorded in
    percent, imported as ``gear_frac``, replayed through its own drag and pitching-moment gains."""
    from aerosim.dataimport import canonical_unit
    from aerosim.replay import compare, replay
    from aerosim.world import fly

    ac = stabiliser_aircraft(tmp_path / "c172g", GEAR, {"gear": ("CD", "Cm")},
                             {"CD.F_gear.F0": (0.03, 0.01), "Cm.F_gear.F0": (-0.02, 0.01)})
    v = Vehicle.load(ac)
    assert v.surface("gear").channel == "gear_frac" and v.input_channels() == ["gear_frac"]
    flight = fly("longitudinal", seed=2, aircraft_dir=ac, duration_s=16.0)
    m = flight.measured.frame.copy()
    assert m["gear_frac"].max() > 0.98 and abs(m["gear_frac"].iloc[0]) < 0.01
    m["GEAR_PCT"] = 100.0 * m.pop("gear_frac")
    m.to_csv(tmp_path / "rec.csv", index=False)
    lines = [f'{c} = {{ column = "{c}", unit = "{canonical_unit(c)}" }}' for c in m.columns
             if c not in ("time_s", "GEAR_PCT")]
    head = '[time]\ncolumn = "time_s"\nunit = "s"\n\n[channels]\n' + "\n".join(lines) + "\n"
    (tmp_path / "map.toml").write_text(head + 'gear_frac = { column = "GEAR_PCT", unit = "percent" }\n')
    assert main(["import", str(tmp_path / "rec.csv"), "--map", str(tmp_path / "map.toml"), "--for", "replay",
                 "--aircraft", str(ac), "--out", str(tmp_path / "flight")]) == 0
    imported = FlightData.read(tmp_path / "flight" / "flight.csv")
    np.testing.assert_allclose(imported["gear_frac"], flight.measured["gear_frac"], atol=1e-9)
    # the percentages declared as a fraction are refused by range, naming the channel
    (tmp_path / "bad.toml").write_text(head + 'gear_frac = { column = "GEAR_PCT", unit = "1" }\n')
    assert main(["import", str(tmp_path / "rec.csv"), "--map", str(tmp_path / "bad.toml"), "--aircraft", str(ac),
                 "--out", str(tmp_path / "bad")]) == 2
    assert not (tmp_path / "bad").exists()
    truth = ParameterSet.from_dict(flight.truth["parameters"])
    without = truth.copy().set("CD.F_gear.F0", 0.0).set("Cm.F_gear.F0", 0.0)
    table = compare(imported, [replay(imported, v, truth, 0.0, 16.0, label="with"),
                               replay(imported, v, without, 0.0, 16.0, label="without")]).set_index(["params", "channel"])
    got, ignored = table.loc["with"], table.loc["without"]
    assert got.loc["q_rad_s", "tic"] < 0.1 and ignored.loc["q_rad_s", "tic"] > 2 * got.loc["q_rad_s", "tic"], table
    assert ignored.loc["ax_m_s2", "rms"] > 2 * got.loc["ax_m_s2", "rms"], table   # the gear's drag


# --------------------------------------------------------------------------- further terms (issue 20)
TERMS = '''[model.terms]
CS = ["vww", "vwww"]
Cn = ["vww"]
Cm = ["uwww", "speed"]
CL = ["speed"]

'''


def terms_aircraft(dest: Path) -> Path:
    """The c172 with further terms: the sideslip gains to third order in w, C_m to u w^3, and C_L,
    C_m with a speed dependence at constant Mach about V_ref = 55 m/s."""
    shutil.copytree(C172, dest, dirs_exist_ok=True)
    text = (C172 / "vehicle.toml").read_text().replace("[model]\nmax_mach = 0.4", "[model]\nmax_mach = 0.4\nv_ref_m_s = 55.0")
    assert "v_ref_m_s" in text
    (dest / "vehicle.toml").write_text(text.replace("[propulsion]", TERMS + "[propulsion]", 1))
    v = Vehicle.load(dest)
    for name in ("preflight.json", "prior.json"):
        p = v.parameters_for(ParameterSet.load(C172 / "params" / name))
        p.set("CS.F_vww.F0", -0.8).set("CS.F_vwww.F0", 1.5).set("Cn.F_vww.F0", 0.3)
        p.set("Cm.F_uwww.F0", -2.0).set("Cm.F_speed.F0", 0.01).set("CL.F_speed.F0", 0.05)
        p.save(dest / "params" / name)
    return dest


def test_the_default_catalog_is_exactly_the_papers():
    from aerosim.catalog import CATALOG, catalog_with

    assert catalog_with() is CATALOG and catalog_with({}, {}) is CATALOG
    p = ParameterSet.load(C172 / "params" / "preflight.json")
    assert p.catalog is CATALOG and not p.terms and "terms" not in p.to_dict()


def test_further_terms_are_numbered_after_the_papers_and_before_the_inputs(tmp_path):
    ac = terms_aircraft(tmp_path / "t")
    v = Vehicle.load(ac)
    assert v.terms == {"CS": ("vww", "vwww"), "CL": ("speed",), "Cm": ("uwww", "speed"), "Cn": ("vww",)}
    p = ParameterSet.load(ac / "params" / "preflight.json").with_inputs({"stabiliser": ("Cm",)})
    names = p.gain_names[93:]
    assert names == ("CS.F_vww", "CS.F_vwww", "CL.F_speed", "Cm.F_uwww", "Cm.F_speed", "Cn.F_vww", "Cm.F_stabiliser")
    assert [t.number for t in p.catalog[93:]] == [15, 16, 18, 18, 19, 15, 20]
    again = ParameterSet.from_dict(p.to_dict(), "roundtrip")
    assert again.terms == p.terms and again.v_ref_m_s == 55.0 and np.array_equal(again.values, p.values)


@pytest.mark.parametrize("terms, message", [
    ('CS = ["vw"]', "already a term of the paper's model"),
    ('CS = ["ww"]', "even in v = sin(beta), but CS is odd"),
    ('Cm = ["uvw"]', "odd in v = sin(beta), but Cm is even"),
    ('Cl = ["speed"]', "speed terms are for CD, CL, Cm"),
    ('CL = ["uwwwww"]', "degree 6, at most 5"),
    ('CL = ["alpha"]', "neither a monomial"),
    ('CL = ["uww", "wwu"]', "lists a term twice"),
    ('CL = ["speed"]', "needs model.v_ref_m_s"),
])
def test_a_bad_further_term_is_refused_naming_the_field(tmp_path, terms, message):
    src = (C172 / "vehicle.toml").read_text().replace("[propulsion]", f"[model.terms]\n{terms}\n\n[propulsion]", 1)
    (tmp_path / "vehicle.toml").write_text(src)
    with pytest.raises(VehicleError, match=re.escape(message)):
        Vehicle.load(tmp_path)


def test_further_terms_against_numpy_and_their_jacobian(tmp_path):
    ac = terms_aircraft(tmp_path / "t")
    p = ParameterSet.load(ac / "params" / "preflight.json")
    model = StructuredAeroModel(p)
    paper = StructuredAeroModel(ParameterSet.load(C172 / "params" / "preflight.json"))
    rng = np.random.default_rng(5)
    n = 300
    s = AeroState(mach=rng.uniform(0.1, 0.35, n), alpha=rng.uniform(-0.1, 0.3, n), beta=rng.uniform(-0.2, 0.2, n),
                  p_hat=0.0, q_hat=0.0, r_hat=0.0, alphadot_hat=0.0, betadot_hat=0.0,
                  de=rng.uniform(-0.1, 0.1, n), da=0.0, dr=0.0, tas_m_s=rng.uniform(40.0, 70.0, n))
    got, base = model.coefficients(s), paper.coefficients(s)
    a, b = s.alpha, s.beta
    u, v, w = np.cos(a) * np.cos(b), np.sin(b), np.sin(a) * np.cos(b)
    h = 1.0 / (1.0 + np.exp(2.0 * (s.mach - 1.0) * 10.0))   # Eq. 16, neutral shape, F0 only
    dv = s.tas_m_s / 55.0 - 1.0
    np.testing.assert_allclose(got.CS - base.CS, h * (-0.8 * v * w ** 2 + 1.5 * v * w ** 3), rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(got.Cn - base.Cn, h * 0.3 * v * w ** 2, rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(got.Cm - base.Cm, h * (-2.0 * u * w ** 3 + 0.01 * dv), rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(got.CL - base.CL, h * 0.05 * dv, rtol=1e-10, atol=1e-15)
    for c in ("CD", "Cl"):
        np.testing.assert_allclose(got[c], base[c], rtol=0, atol=1e-15)
    for i in range(0, n, 61):
        r = s.row(i)
        one = model.coefficients_one(**r, tas_m_s=float(s.tas_m_s[i]))
        np.testing.assert_allclose(one, got.as_array()[i], rtol=1e-12, atol=1e-14)
    names = ["CS.F_vwww.F0", "Cm.F_uwww.F0", "Cm.F_speed.F0", "CL.F_speed.F0"]
    jac = model.jacobian(s, names).dense()
    for k, name in enumerate(names):
        up, dn = p.copy().set(name, p.value(name) + 1e-6), p.copy().set(name, p.value(name) - 1e-6)
        fd = (StructuredAeroModel(up).coefficients(s).as_array() - StructuredAeroModel(dn).coefficients(s).as_array()) / 2e-6
        np.testing.assert_allclose(jac[:, :, k], fd, rtol=1e-6, atol=1e-10)
    with pytest.raises(Exception, match="tas_m_s"):
        model.coefficients(AeroState.from_mapping({"mach": [0.2], "alpha": [0.1]}))


@pytest.mark.parametrize("mode", ["analytic", "tabulated", "callback"])
def test_jsbsim_forms_of_the_further_terms_match_numpy(tmp_path, mode):
    from conftest import jsbsim_forms_match

    jsbsim_forms_match(terms_aircraft(tmp_path / "t"), mode, tmp_path, ("CS.F_vwww.F0", "Cm.F_speed.F0"))


def test_a_parameter_set_without_the_vehicles_terms_is_refused(tmp_path):
    from aerosim.jsbsim.xmlwriter import generate

    ac = terms_aircraft(tmp_path / "t")
    with pytest.raises(AerosimError, match=r"further terms \(none\).*CS: vww, vwww"):
        generate(Vehicle.load(ac), ParameterSet.load(C172 / "params" / "preflight.json"), "analytic")


def test_the_preflight_fit_fits_further_monomials_to_a_database_that_has_them():
    """A database made by FTB1's preflight model plus v w^2 in C_S and u w^3 in C_m (F0 and Fsup),
    on the stand-in's grid: fitted from a prior in which both gains are zero, they are recovered
    (the monomials join the sideslip and the static sweeps)."""
    from conftest import database_from_model

    from aerosim.adb import AeroDatabase
    from aerosim.ident.preflight import fit_preflight

    ftb1 = ROOT / "aircraft" / "ftb1"
    stand_in = AeroDatabase.load(ftb1 / "adb")
    prior = ParameterSet.load(ftb1 / "params" / "preflight.json").extended(terms={"CS": ("vww",), "Cm": ("uwww",)})
    known = prior.copy().set_gain("CS.F_vww", F0=-0.3, Fsup=-0.2).set_gain("Cm.F_uwww", F0=-0.5, Fsup=-0.3)
    fitted, report = fit_preflight(database_from_model(known, stand_in), prior, shapes=False, starts=1)
    for n in ("CS.F_vww.F0", "CS.F_vww.Fsup", "Cm.F_uwww.F0", "Cm.F_uwww.Fsup"):
        assert fitted.value(n) == pytest.approx(known.value(n), rel=1e-5), n
        assert fitted.free[fitted.index(n)]
    assert max(report.max_error_pct.values()) < 1e-4

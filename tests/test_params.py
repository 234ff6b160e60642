"""Parameter sets as data: JSON round trip, validation errors naming the field, the shipped set."""

from __future__ import annotations

import copy
import importlib.util
import json

import numpy as np
import pytest

from aerosim import ParameterSet, AeroState
from aerosim.catalog import table1_gain, term
from aerosim.errors import ParameterError

from conftest import FTB1


def test_round_trip(tmp_path, random_params):
    path = random_params.save(tmp_path / "p.json")
    back = ParameterSet.load(path)
    np.testing.assert_array_equal(back.values, random_params.values)
    np.testing.assert_array_equal(back.std, random_params.std)
    np.testing.assert_array_equal(back.free, random_params.free)
    assert back.name == random_params.name
    assert json.loads(path.read_text())["format"] == "aerosim.parameters"
    assert not list(tmp_path.glob("*.tmp"))


@pytest.fixture()
def good_dict(prior):
    return prior.to_dict()


def _load(tmp_path, data, text=None):
    path = tmp_path / "bad.json"
    path.write_text(text if text is not None else json.dumps(data))
    return ParameterSet.load(path)


def test_unknown_gain_is_named(tmp_path, good_dict):
    good_dict["gains"]["CL.F_wu"] = good_dict["gains"]["CL.F_uw"]
    with pytest.raises(ParameterError, match=r"bad.json: gains: unknown gain 'CL.F_wu'; did you mean .*CL.F_uw"):
        _load(tmp_path, good_dict)


def test_missing_gain_is_named(tmp_path, good_dict):
    del good_dict["gains"]["Cn.F_r3"]
    with pytest.raises(ParameterError, match="missing Cn.F_r3"):
        _load(tmp_path, good_dict)


def test_missing_field_is_named(tmp_path, good_dict):
    d = copy.deepcopy(good_dict)
    del d["gains"]["CD.F_uu"]["F0"]["std"]
    with pytest.raises(ParameterError, match=r"gains\.CD\.F_uu\.F0\.std: missing"):
        _load(tmp_path, d)
    d = copy.deepcopy(good_dict)
    del d["gains"]["CD.F_uw"]["xi"]
    with pytest.raises(ParameterError, match=r"gains\.CD\.F_uw\.xi: missing"):
        _load(tmp_path, d)


@pytest.mark.parametrize("bad", ["NaN", "Infinity", "-Infinity", '"1.0"', "true"])
def test_non_finite_or_non_numeric_value_is_named(tmp_path, good_dict, bad):
    text = json.dumps(good_dict).replace('"CL.F_uw": {"F0": {"value": 4.41',
                                         f'"CL.F_uw": {{"F0": {{"value": {bad}', 1)
    assert text != json.dumps(good_dict)
    with pytest.raises(ParameterError, match=r"gains\.CL\.F_uw\.F0\.value: must be a finite number"):
        _load(tmp_path, None, text)


def test_other_field_errors(tmp_path, good_dict):
    d = copy.deepcopy(good_dict)
    d["gains"]["CL.F_uw"]["F0"]["free"] = "yes"
    with pytest.raises(ParameterError, match=r"CL\.F_uw\.F0\.free: must be true or false"):
        _load(tmp_path, d)
    d = copy.deepcopy(good_dict)
    d["gains"]["CL.F_uw"]["F0"]["std"] = -1
    with pytest.raises(ParameterError, match=r"CL\.F_uw\.F0\.std: must be >= 0"):
        _load(tmp_path, d)
    d = copy.deepcopy(good_dict)
    d["gains"]["CL.F_uw"]["zeta"] = d["gains"]["CL.F_uw"]["F0"]
    with pytest.raises(ParameterError, match=r"CL\.F_uw: unknown parameter\(s\) zeta"):
        _load(tmp_path, d)
    d = copy.deepcopy(good_dict)
    d["format"] = "something"
    with pytest.raises(ParameterError, match="field 'format'"):
        _load(tmp_path, d)
    with pytest.raises(ParameterError, match="not valid JSON"):
        _load(tmp_path, None, "{ nope")
    with pytest.raises(ParameterError, match="cannot read"):
        ParameterSet.load(tmp_path / "absent.json")


def test_invalid_mach_shape_names_gain_and_mach(tmp_path, good_dict):
    good_dict["gains"]["Cm.F_uw"]["eps"]["value"] = 0.0  # with m = 1: denominator 0 at M = 1
    with pytest.raises(ParameterError, match=r"Cm\.F_uw: .* at Mach 1\.000"):
        _load(tmp_path, good_dict)


def test_save_refuses_invalid_set_and_writes_nothing(tmp_path, preflight):
    bad = preflight.copy().set("CL.F_uw.eps", 0.0)
    with pytest.raises(ParameterError):
        bad.save(tmp_path / "out.json")
    assert list(tmp_path.iterdir()) == []


def test_shipped_prior_matches_its_build_script(prior):
    spec = importlib.util.spec_from_file_location("build_prior", FTB1 / "params" / "build_prior.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.build().to_dict() == prior.to_dict()


@pytest.mark.parametrize("symbol, value", [
    ("F10^D", 0.059), ("F1sup^D", -1.29), ("F20^D", -6e-5), ("F2sup^D", -0.13), ("F30^D", 4.12),
    ("F3sup^D", 4.81), ("F10^L", 0.04), ("F1sup^L", -0.32), ("F20^L", 4.41), ("F2sup^L", 8.14),
    ("F90^L", 1.59), ("F9sup^L", 0.86), ("F1sup^m", -0.06), ("F2sup^m", -0.22), ("F5sup^m", -4.15),
    ("F9sup^m", -1.49),
])
def test_prior_uses_table1_values(prior, symbol, value):
    gain, param = table1_gain(symbol)
    assert prior.value(f"{gain}.{param}") == value


def test_table1_symbols_map_to_catalog():
    assert table1_gain("F5sup^m") == ("Cm.G_uq", "Fsup")
    assert table1_gain("F10^D") == ("CD.F_uu", "F0")
    with pytest.raises(KeyError):
        table1_gain("F99sup^m")
    with pytest.raises(KeyError, match="did you mean"):
        term("CL.F_uv")


def test_preflight_reproduces_sec_VA_trends(preflight_model):
    """C_L_alpha ~ 4.6/rad at low Mach with its maximum near M = 1; C_m_alpha slightly positive
    subsonic, strongly negative transonic/supersonic; C_D0 rising through drag divergence."""
    M = np.linspace(0.2, 2.0, 901)
    g = preflight_model.gains(M)
    from aerosim.catalog import GAIN_INDEX as GI

    cla = g[:, GI["CL.F_uw"]]
    assert cla[M.searchsorted(0.3)] == pytest.approx(4.6, abs=0.15)
    assert 0.85 <= M[np.argmax(cla)] <= 1.1
    cma = g[:, GI["Cm.F_uw"]]
    assert 0 < cma[M.searchsorted(0.5)] < 0.1
    assert cma[M.searchsorted(1.1)] < -0.15 and cma[M.searchsorted(1.5)] < -0.15
    cd0 = g[:, GI["CD.F_uu"]]
    assert cd0[M.searchsorted(1.2)] > 1.5 * cd0[M.searchsorted(0.6)]
    assert np.all(g[:, GI["Cm.F_uu"]] < 0)  # C_m(alpha = 0) negative everywhere


def test_trimmed_flight_plausible(preflight_model):
    """At the DTFT1 reference alpha = 7 deg the elevator trim is well inside the +-25 deg limit."""
    for mach in (0.6, 0.9, 1.05):
        de = np.linspace(-0.4, 0.4, 4001)
        s = AeroState.from_mapping({"mach": np.full_like(de, mach), "alpha": np.full_like(de, np.radians(7)), "de": de})
        cm = preflight_model.coefficients(s).Cm
        k = np.argmin(np.abs(cm))
        assert abs(cm[k]) < 1e-3 and abs(np.degrees(de[k])) < 10.0, mach

"""The identified envelope (aerosim.envelope, ParameterSet.envelope): recorded by the two-step
identification, kept by the parameter file, checked against the flight a diagnosis is given."""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerosim.envelope import MARGIN, beyond, envelope_of
from aerosim.errors import ParameterError
from aerosim.params import ParameterSet


def test_the_envelope_is_the_quantiles_of_the_states_in_their_units():
    n = 1001
    x = np.linspace(0.0, 1.0, n)
    env = envelope_of(0.6 + 0.4 * x, np.radians(2 + 6 * x), np.radians(-1 + 2 * x), -0.01 + 0.02 * x, np.radians(-3 * x))
    assert env["mach"] == pytest.approx((0.602, 0.998), abs=1e-9)        # numpy's quantiles, 0.5 % in
    assert env["alpha_deg"] == pytest.approx((2.03, 7.97), abs=1e-9)
    assert env["de_deg"] == pytest.approx((-2.985, -0.015), abs=1e-9)


def test_a_flight_is_beyond_the_envelope_only_past_the_margin():
    identified = {"mach": (0.6, 1.1), "alpha_deg": (1.0, 7.0)}
    assert beyond(identified, {"mach": (0.6 - 0.5 * MARGIN["mach"], 1.1), "alpha_deg": (1.0, 7.9)}) == []
    out = beyond(identified, {"mach": (0.3, 1.0), "alpha_deg": (5.7, 16.1), "beta_deg": (-3.0, 3.0)})
    assert [(o["quantity"], round(o["beyond"], 6)) for o in out] == [("mach", 0.3), ("alpha_deg", 9.1)]


def test_the_parameter_file_keeps_the_envelope_and_names_a_bad_one(preflight, tmp_path):
    p = preflight.copy()
    p.envelope = {"mach": (0.57, 1.09), "alpha_deg": (0.9, 7.2)}
    path = p.save(tmp_path / "p.json")
    assert ParameterSet.load(path).envelope == p.envelope
    assert "envelope" not in json.loads(preflight.save(tmp_path / "q.json").read_text())
    data = json.loads(path.read_text())
    for bad, what in (({"mach": [1.1, 0.5]}, "envelope.mach"), ({"alfa_deg": [0, 1]}, "envelope.alfa_deg"),
                      ({"mach": [0.5, float("nan")]}, "envelope.mach")):
        data["envelope"] = bad
        with pytest.raises(ParameterError, match=what):
            ParameterSet.from_dict(data, source="p.json")


def test_the_beyond_envelope_error_is_offered_only_above_the_identified_alpha(vehicle):
    """model_error_beyond_envelope: not excited when the flight's alpha stays within the margin of
    the identified range's top, or when the parameter file records none; excited above it; its
    increments act only above the edge (the derived state max(0, alpha - edge))."""
    import pandas as pd

    from aerosim.gap.candidates import BEYOND_ENVELOPE, MODEL_ERRORS, Context

    assert BEYOND_ENVELOPE.name in MODEL_ERRORS

    def ctx(alpha_top_deg, envelope):
        t = np.linspace(0.0, 10.0, 1001)
        rec = pd.DataFrame({"time_s": t, "alpha_rad": np.radians(2.0 + (alpha_top_deg - 2.0) * t / 10.0)})
        return Context(vehicle, t, np.array(["q_rad_s"] * t.size), np.zeros(t.size), (0.0, 10.0),
                       lambda x: np.full(np.size(x), 0.8), rec, envelope)

    identified = {"alpha_deg": (0.9, 7.2)}
    assert "not excited" in BEYOND_ENVELOPE.excited(BEYOND_ENVELOPE, ctx(7.2 + 0.5 * MARGIN["alpha_deg"], identified))
    assert "records no identified" in BEYOND_ENVELOPE.excited(BEYOND_ENVELOPE, ctx(16.0, {}))
    assert BEYOND_ENVELOPE.excited(BEYOND_ENVELOPE, ctx(16.0, identified)) is None
    aug = BEYOND_ENVELOPE.augmentation(np.array([1.0, 2.0, 3.0, 4.0, 5.0]), vehicle)
    assert aug.increments == {("CL", "alpha_above"): 1.0, ("CL", "alpha_above2"): 2.0, ("Cm", "alpha_above"): 3.0,
                              ("Cm", "alpha_above2"): 4.0, ("CD", "alpha_above"): 5.0}

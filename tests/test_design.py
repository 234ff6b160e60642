"""What to fly next (aerosim.gap.design): the trial inputs, their limits, and the separation they predict."""

from __future__ import annotations

import numpy as np
import pytest

from aerosim.gap.design import TrialInput, surface_deltas, trial_inputs
from aerosim.replay import check_flight
from aerosim.world import fly


def test_a_trial_input_moves_its_own_pseudo_control_only(vehicle):
    """Checked with the vehicle's own forward mixing (Eq. 29-30), not the solver that inverted it."""
    for control in ("de", "da", "dr"):
        deltas = surface_deltas(vehicle, control)
        positions = {s.name: deltas.get(s.name, 0.0) for s in vehicle.surfaces}
        got = vehicle.pseudo_controls(positions)
        for c, v in got.items():
            assert float(v) == pytest.approx(1.0 if c == control else 0.0, abs=1e-12), (control, c)


def test_trial_inputs_stay_within_the_surfaces_limits(vehicle):
    part = check_flight(fly("dtft1", seed=1).measured, vehicle, 17.0, 44.0)
    trials = trial_inputs(vehicle, part, (17.0, 44.0))
    kinds = {(t.kind, t.control) for t in trials}
    assert {("doublet", c) for c in ("de", "da", "dr")} | {("multisine", c) for c in ("de", "da", "dr")} <= kinds
    t = np.arange(17.0, 44.0, 0.001)
    for trial in trials:
        x = trial.signal(t)
        assert np.max(np.abs(x)) <= trial.amplitude_rad * (1 + 1e-3)
        assert np.max(np.abs(x)) > 0.5 * trial.amplitude_rad, trial.describe()   # the input is really there
        for name, k in surface_deltas(vehicle, trial.control).items():
            s = vehicle.surface(name)
            measured = np.interp(t, part["time_s"], part[s.channel])
            flown = measured + k * x
            assert s.min_rad <= flown.min() and flown.max() <= s.max_rad, (trial.describe(), name)
            added_rate = np.max(np.abs(np.diff(k * x))) / 0.001
            assert added_rate <= 0.5 * s.rate_limit_rad_s * 1.01, (trial.describe(), name, added_rate)


def test_a_doublet_is_up_then_down_and_a_multisine_peaks_at_its_amplitude():
    d = TrialInput("doublet", "de", 0.02, start_s=10.0, width_s=1.0, ramp_s=0.01)
    t = np.array([9.0, 10.5, 11.5, 13.0])
    assert d.signal(t) == pytest.approx([0.0, 0.02, -0.02, 0.0])
    m = TrialInput("multisine", "da", 0.03, start_s=0.0, end_s=20.0)
    x = m.signal(np.linspace(0.0, 20.0, 4001))
    assert np.max(np.abs(x)) == pytest.approx(0.03, rel=1e-3)
    # its power sits in the band: an FFT (numpy, not the synthesis) of one period
    tt = np.arange(0.0, 20.0, 0.01)
    spec = np.abs(np.fft.rfft(m.signal(tt))) ** 2
    f = np.fft.rfftfreq(tt.size, 0.01)
    assert spec[(f >= 0.2 - 1e-9) & (f <= 2.0 + 1e-9)].sum() > 0.99 * spec.sum()
    rms = float(np.sqrt(np.mean(m.signal(tt) ** 2)))
    # its crest factor: the phases keep the peak low (six harmonics in phase: 6 / sqrt(3) = 3.46)
    assert 0.03 / rms < 0.7 * 6 / np.sqrt(3)


@pytest.fixture(scope="module")
def ambiguous(tmp_path_factory):
    """An alpha-dot flight the held-out data cannot tell from a wake lag (the study's pair), with
    the benchmark's reference model and only those two hypotheses offered."""
    from aerosim.gap import diagnose
    from aerosim.gap.bench import BACKGROUND, reference_model
    from aerosim.vehicle import Vehicle
    from conftest import FTB1

    vehicle = Vehicle.load(FTB1)
    ref = reference_model(0, tmp_path_factory.mktemp("reference"))
    d = diagnose(fly("dtft1", ["unsteady", *BACKGROUND], seed=3).measured, vehicle, ref, start=17.0, end=41.0,
                 max_effects=1, candidates=["unsteady_alphadot", "wake_lag"])
    return vehicle, ref, d


@pytest.mark.slow
def test_an_ambiguous_answer_comes_with_the_input_that_would_separate_it(ambiguous):
    from aerosim.gap.report import markdown

    vehicle, _, d = ambiguous
    assert d.ambiguous and {a["effect"] for a in d.answer_set} == {"unsteady_alphadot", "wake_lag"}
    nxt = d.next_input
    assert nxt is not None and nxt["input"] is not None
    assert nxt["input"]["control"] == "de"          # a pitch effect against a pitch effect
    assert nxt["separation_sigma"] >= 5 * nxt["flown_separation_sigma"], nxt
    seps = [t["separation_sigma"] for t in nxt["trials"] if t["separation_sigma"] is not None]
    assert nxt["separation_sigma"] == max(seps) and len(seps) == len(nxt["trials"])
    assert d.summary()["next_input"]["input"]["description"] == nxt["input"]["description"]
    text = markdown(d, "the alpha-dot flight")
    assert "What to fly next" in text and nxt["input"]["description"] in text


@pytest.mark.slow
def test_the_designed_input_flown_in_the_world_separates_what_the_record_could_not(ambiguous):
    """The proof: the world flies the proposed input (added to the actuator commands, the flight
    control closed around it, turbulence and sensor noise as before) and the diagnosis, asked
    again, now tells the alpha-dot effect from the wake lag; the input the design ranked last
    does not."""
    from aerosim.gap import diagnose
    from aerosim.gap.bench import BACKGROUND
    from aerosim.gap.design import TrialInput

    vehicle, ref, d = ambiguous
    trials = [t for t in d.next_input["trials"] if t["separation_sigma"] is not None]
    worst = min(trials, key=lambda t: t["separation_sigma"])
    answers = {}
    for label, spec in (("best", d.next_input["input"]), ("worst", worst)):
        exc = TrialInput.from_dict(spec).surface_signals(vehicle)
        f = fly("dtft1", ["unsteady", *BACKGROUND], seed=3, excitation=exc).measured
        again = diagnose(f, vehicle, ref, start=17.0, end=41.0, max_effects=1,
                         candidates=["unsteady_alphadot", "wake_lag"], design_next=False)
        answers[label] = [a["effect"] for a in again.answer_set]
    assert answers["best"] == ["unsteady_alphadot"], answers
    assert len(answers["worst"]) == 2, answers


def test_an_effect_that_collapses_once_reidentified_is_answered_as_a_base_model_error():
    """Issue 22 item 6: the re-identification kept the derivative corrections and none of the
    effect's amplitudes (each within 2 sigma of zero): the answer is the model error of the axis
    whose correction is the most significant; one amplitude clear of zero keeps the effect."""
    from aerosim.gap import CANDIDATES
    from aerosim.gap.diagnose import collapse
    from aerosim.gap.which import Score

    cg = CANDIDATES["cg_offset"]
    re = Score("cg_offset+reidentified", cg.acts_on,
               parameters={"dx_m": 0.01, "dz_m": -0.02, "dCm0": 0.004, "dCm_dalpha": -0.03, "dCl_dbeta": 1e-4},
               std={"dx_m": 0.02, "dz_m": 0.05, "dCm0": 0.0005, "dCm_dalpha": 0.01, "dCl_dbeta": 1e-4})
    got = collapse(cg, re)
    assert got is not None and got["answer"] == "model_error_longitudinal"
    assert list(got["corrections"])[:2] == ["dCm0", "dCm_dalpha"]          # by significance (8 and 3 sigma)
    assert got["amplitudes"] == {"dx_m": [0.01, 0.02], "dz_m": [-0.02, 0.05]}
    re.parameters["dx_m"] = 0.05                                           # 2.5 sigma: the effect stands
    assert collapse(cg, re) is None
    lag = CANDIDATES["wake_lag"]                                           # shape parameters do not count
    re2 = Score("wake_lag+reidentified", lag.acts_on,
                parameters={"lag_lengths": 5.0, "dCL_dalpha_lagged": 0.1, "dCm_dalpha_lagged": -0.01, "dCm0": 0.01},
                std={"lag_lengths": 0.1, "dCL_dalpha_lagged": 0.2, "dCm_dalpha_lagged": 0.01, "dCm0": 0.001})
    assert collapse(lag, re2)["answer"] == "model_error_longitudinal"

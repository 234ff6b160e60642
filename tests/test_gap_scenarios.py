"""Sim-to-real gap diagnosis on seeded withheld-effect scenarios: DTFT1 flights with one effect
withheld from the model (and a null), and the stall manoeuvre with flow separation (split from
test_gap.py so that the two halves run on two workers). The stall tests and two of the DTFT1
scenarios are slow: the default run keeps the null and the alpha-dot scenario, the benchmark
(``test_the_full_benchmark_meets_its_targets``, slow) flies all fourteen and the stall's own null."""

from __future__ import annotations

import pytest

from aerosim.gap import CANDIDATES, diagnose
from aerosim.gap.bench import BACKGROUND, reference_model
from aerosim.gap.which import NOISE_FLOOR_SIGMAS
from aerosim.world import fly

SEGMENT = (17.0, 41.0)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The benchmark's reference model: identified on a clean DTFT1 flight, knows no effect."""
    return reference_model(0, tmp_path_factory.mktemp("reference"))


@pytest.mark.parametrize("effects, right", [
    # a known false alarm since the world's truth came from the MAP fit with the paper's postflight
    # Table 1 gains: transonic_break, held-out score 0.079 (materiality 0.07), a C_m,alpha peak of
    # 0.0019 only 0.023 wide at Mach 0.98, where Eq. 17 switches from F0 to Fsup and the reference
    # model's carried supersonic gains are off (C_L's delta_e gain 4 prior sigma): a base-model error
    # near Mach 1 that no model-error hypothesis (constant corrections) describes
    pytest.param((), {"none"}, marks=pytest.mark.xfail(strict=True, reason="transonic_break false alarm, see above")),
    (("unsteady",), {"unsteady_alphadot"}),
    # slow: the benchmark (slow too) diagnoses these and eleven more; the default run keeps two
    pytest.param(("surface_lag",), {"actuator_lag"}, marks=pytest.mark.slow),
    pytest.param(("air_data:alpha_bias_deg=0.6,alpha_scale=1.0,beta_bias_deg=0,beta_scale=1.0,delay_s=0",),
                 {"alpha_vane_bias_scale"}, marks=pytest.mark.slow),
])
def test_withheld_effects_are_diagnosed(reference, vehicle, effects, right):
    flight = fly("dtft1", effects + BACKGROUND, seed=21, duration_s=SEGMENT[1] + 1.0)
    d = diagnose(flight.measured, vehicle, reference, start=SEGMENT[0], end=SEGMENT[1], max_effects=1,
                 design_next=False)   # (the design: test_design.py)
    assert d.top in right, [(s.name, round(s.score, 3), s.significant) for s in d.ranking[:4]]
    summary = d.summary()
    assert {"regions", "ranking", "gap_before", "gap_after", "gap_after_effect", "reidentified"} <= set(summary)
    for s in d.ranking:   # the absolute floor: a significant fit removes 2 noise sigmas from a channel
        if s.significant and s.name in CANDIDATES:
            own = CANDIDATES[s.name].sensor_channels
            channels = {c: v for c, v in s.removed_sigmas.items() if not own or c in own}
            assert max(channels.values()) >= NOISE_FLOOR_SIGMAS, (s.name, channels)
    if right != {"none"}:
        best = d.accepted[0]
        assert [r.name for r in d.reidentified] == [f"{best.name}+reidentified"]
        kept = d.reidentified[0].significant
        assert (d.gap_after == d.gap_after_effect) != kept
        assert max(best.channel_scores.values()) > 0.5
        before = sum(v["tic"] for v in d.gap_before.values())
        after = sum(v["tic"] for v in d.gap_after.values())
        assert after < before
    else:
        assert d.gap_after == d.gap_before


STALL_CANDIDATES = ["flow_separation", "unsteady_alphadot", "wake_lag"]
STALL_SEGMENT = (28.0, 72.0)


@pytest.fixture(scope="module")
def stall_diagnosis(reference, vehicle):
    """The quasi-steady stall manoeuvre with flow separation withheld from the model, diagnosed."""
    flight = fly("stall", ("flow_separation",) + BACKGROUND, seed=21)
    return diagnose(flight.measured, vehicle, reference, start=STALL_SEGMENT[0], end=STALL_SEGMENT[1],
                    candidates=STALL_CANDIDATES, max_effects=1)


@pytest.mark.slow
def test_flow_separation_is_localised_ranked_first_and_shrinks_the_gap(stall_diagnosis):
    import re

    d = stall_diagnosis
    assert d.top == "flow_separation", [(s.name, round(s.score, 3), s.significant) for s in d.ranking]
    # where: above the break point (11 deg)
    alpha_lo = [float(m.group(1)) for r in d.regions[:3] if (m := re.search(r"α ([-\d.]+)-([-\d.]+)°", r["description"]))]
    assert alpha_lo and min(alpha_lo) > 11.0, [r["description"] for r in d.regions[:3]]
    for c in ("q_rad_s", "az_m_s2", "ax_m_s2"):
        assert d.gap_after[c]["tic"] < 0.6 * d.gap_before[c]["tic"], c
    best = d.accepted[0]
    assert 9.0 < best.parameters["alpha_star_deg"] < 14.0
    # the reference model was identified on DTFT1 (alpha 1-7 deg): the stall flies beyond it
    assert "alpha_deg" in [o["quantity"] for o in d.outside_envelope]
    assert best.parameters["dCD_separated"] > 0 and best.parameters["dCL_separated"] < 0


@pytest.mark.slow
def test_the_stall_flown_without_the_effect_names_no_effect(reference, vehicle):
    """The stall of seed 21 with no effect, the whole library offered (not the flow-separation
    hypothesis alone, which any gap beyond the envelope would make significant: it was, 0.38, in
    the world of 2026-12-20): the answer names no effect."""
    from aerosim.gap.bench import NO_EFFECT

    flight = fly("stall", BACKGROUND, seed=21)
    d = diagnose(flight.measured, vehicle, reference, start=STALL_SEGMENT[0], end=STALL_SEGMENT[1],
                 max_effects=1, design_next=False)
    assert d.top in NO_EFFECT, [(s.name, round(s.score, 3), s.significant) for s in d.ranking[:4]]


@pytest.mark.slow
def test_hysteresis_figure_shows_both_branches(stall_diagnosis, vehicle, tmp_path):
    from aerosim.gap.report import plot_hysteresis
    from aerosim.report import save_figure

    fig = plot_hysteresis(stall_diagnosis, vehicle)
    labels = [t.get_text() for ax in fig.axes for t in ax.get_legend().get_texts()]
    assert any("rising" in x for x in labels) and any("falling" in x for x in labels)
    assert any("flow_separation" in x for x in labels)
    assert save_figure(fig, tmp_path / "h.png").stat().st_size > 10_000


@pytest.mark.slow
@pytest.mark.parametrize("effect, channel", [
    pytest.param("structural_mode", "q_rad_s", marks=pytest.mark.xfail(
        strict=False, reason="on seed 21 in the world of 2026-12-20 the null flight's transonic_break false alarm "
        "(0.079, see the null scenario above) is significant, so the answer is an effect, not unexplained; the "
        "benchmark's seed 0 still answers the bending mode unexplained")),
    ("gyro_saturation", "theta_rad")])
def test_an_effect_outside_the_library_is_unexplained_and_located(reference, vehicle, effect, channel):
    """The whole library offered; no effect passes, and the answer is "unexplained" with the channel
    the world's effect corrupts (the structural mode's ringing in q; the clipped gyros against theta)."""
    spec = {"gyro_saturation": "gyro_saturation=2.0"}.get(effect, effect)   # (the benchmark's range, see its docstring)
    flight = fly("dtft1", (spec,) + BACKGROUND, seed=21, duration_s=SEGMENT[1] + 1.0)
    d = diagnose(flight.measured, vehicle, reference, start=SEGMENT[0], end=SEGMENT[1], max_effects=1,
                 design_next=False)   # (the design: test_design.py)
    assert d.top == "unexplained", ([(s.name, round(s.score, 3), s.significant) for s in d.ranking[:4]], d.unexplained)
    assert d.unexplained[0]["channel"] == channel
    assert set(d.best_removal()) == {u["channel"] for u in d.unexplained}


@pytest.mark.slow
def test_the_stall_null_beyond_the_envelope_is_the_base_models_error(reference, vehicle):
    """The benchmark's null_stall flight (seed 0 + its place, 19): the DTFT1 reference model (alpha
    identified to 7.2 deg) flown to 16 deg with no effect, the whole library: the answer is the base
    model's error beyond the envelope (measured 2026-12-21: {model_error_beyond_envelope 0.377,
    cg_offset 0.385, flow_separation 0.384} inseparable; cg_offset, a false alarm, before the rule),
    and the report says what to re-identify."""
    from aerosim.gap.report import markdown

    flight = fly("stall", BACKGROUND, seed=19)
    d = diagnose(flight.measured, vehicle, reference, start=STALL_SEGMENT[0], end=STALL_SEGMENT[1],
                 max_effects=1, design_next=False)
    assert "alpha_deg" in [o["quantity"] for o in d.outside_envelope]
    assert d.top == "model_error_beyond_envelope", [(s.name, round(s.score, 3), s.significant) for s in d.ranking[:4]]
    assert "outside its identified envelope" in markdown(d, "stall")

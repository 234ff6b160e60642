"""When two candidates' held-out scores cannot be told apart (aerosim.gap.which.inseparable).

The standard error of the score difference is checked against its spread over many independent
draws of the residuals (a Monte Carlo written here), not against the formula it implements."""

from __future__ import annotations

import numpy as np

from aerosim.gap.candidates import CANDIDATES
from aerosim.gap.which import Score, inseparable, score_difference

CANDIDATES_BY_NAME = {c.name: c.parameters for c in CANDIDATES.values()}


def _case(rng, n=2000, rate=50.0, keep_a=0.5, keep_b=0.5, channels=2, extra=0.05):
    """Held-out residuals of a base and of two candidates over ``n`` samples per channel: a gap
    drawn as a coloured random process (0.3-s correlation) that the candidates explain ``keep_a``
    and ``keep_b`` of, white sensor noise, and a little noise of each candidate's own."""
    t = np.tile(np.arange(n) / rate, channels)
    held = np.ones(t.size, bool)
    held[: n // 4] = False                       # some rows are fit rows, not held out
    phi = np.exp(-1.0 / (0.3 * rate))
    e = rng.normal(0.0, np.sqrt(1 - phi ** 2), t.size)
    gap = np.empty(t.size)
    gap[0] = rng.normal()
    for k in range(1, t.size):
        gap[k] = phi * gap[k - 1] + e[k]
    noise = rng.normal(0.0, 0.5, t.size)
    r0 = gap + noise
    a = Score("a", "", significant=True, heldout_residual=(1 - keep_a) * gap + noise + rng.normal(0.0, extra, t.size))
    b = Score("b", "", significant=True, heldout_residual=(1 - keep_b) * gap + noise + rng.normal(0.0, extra, t.size))
    return t, held, r0, a, b


def test_the_difference_is_the_score_difference_and_its_error_matches_its_spread():
    rng = np.random.default_rng(11)
    draws, ses = [], []
    for _ in range(200):
        t, held, r0, a, b = _case(rng, keep_a=0.6, keep_b=0.5)
        D, se = score_difference(t, held, r0, a, b)
        J0 = np.sum(r0[held] ** 2)
        direct = (np.sum(b.heldout_residual[held] ** 2) - np.sum(a.heldout_residual[held] ** 2)) / J0
        assert np.isclose(D, direct, rtol=1e-12, atol=1e-15)
        draws.append(D)
        ses.append(se)
    spread = float(np.std(draws))
    assert 0.7 * spread < np.median(ses) < 1.4 * spread, (spread, np.median(ses))
    assert np.mean(draws) > 2 * spread          # a removes more of the gap: a clear lead


def test_a_clear_lead_is_an_answer_and_a_tie_is_a_set():
    rng = np.random.default_rng(3)
    t, held, r0, a, b = _case(rng, keep_a=0.8, keep_b=0.3)
    assert [x["effect"] for x in inseparable(t, held, r0, [a, b])] == ["a"]
    t, held, r0, a, b = _case(rng, keep_a=0.5, keep_b=0.5)
    both = inseparable(t, held, r0, [a, b])
    assert [x["effect"] for x in both] == ["a", "b"]
    assert abs(both[1]["lead"]) <= 2 * both[1]["lead_se"] and both[1]["lead_se"] > 0
    a.name, b.name = "unsteady_alphadot", "model_error_lateral"   # a pitch effect, a lateral error:
    assert [x["effect"] for x in inseparable(t, held, r0, [a, b])] == ["unsteady_alphadot"]   # not rivals
    b.name = "model_error_longitudinal"
    assert [x["effect"] for x in inseparable(t, held, r0, [a, b])] == ["unsteady_alphadot", "model_error_longitudinal"]
    a.name, b.name = "a", "b"
    b.significant = False                          # only significant candidates join the set
    assert [x["effect"] for x in inseparable(t, held, r0, [a, b])] == ["a"]
    a.significant = False                          # nothing significant: no answer, no set
    assert inseparable(t, held, r0, [a, b]) == []


def test_a_second_effect_is_retried_on_the_share_of_the_gap_the_first_leaves():
    """The issue's case: a gust removing 3 % of a gap whose alpha-dot aerodynamics remove 60 %
    fell below the old cut-off (half of the 7 % materiality of the whole gap) and was never tried
    against the base with the first effect in it; of the gap left it is 7.5 %."""
    from aerosim.gap.diagnose import retry_pool

    best = Score("unsteady_alphadot", "pitch", score=0.60, significant=True)
    scores = [best, Score("vertical_gust", "pitch", score=0.03), Score("wind_shear", "pitch", score=0.005),
              Score("cg_offset", "pitch", score=0.001, significant=True), Score("mass_error", "pitch", score=0.0)]
    history: dict[str, float] = {}
    pool = retry_pool(scores, best, 0.07, history)
    assert pool == ["vertical_gust", "cg_offset"]       # the gust on 7.5 % of the rest; a significant one
    assert history["vertical_gust"] == 0.03 / 0.4 and "unsteady_alphadot" not in history
    # round 2: the gust is accepted; wind shear, weak in both rounds, is not tried again, while a
    # candidate that fitted well in round 1 and was not scored in round 2 comes back
    history["transonic_break"] = 0.05
    second = Score("vertical_gust", "pitch", score=0.5, significant=True)
    pool = retry_pool([second, Score("cg_offset", "pitch", score=0.0)], second, 0.07, history)
    assert pool == ["transonic_break"] and "vertical_gust" not in history


def test_a_candidate_whose_fit_was_led_astray_is_retried_and_one_not_fitted_is_not():
    """Seen on seed 0's gust beside alpha-dot aerodynamics: in round 1 the 1-cosine gust fitted one
    fold's data as -15 m/s for 0.9 s at 42 s and predicted the other fold worse than no fit (score
    -1.50); judged by its share it was never tried again. A fit that predicts worse than nothing
    was not a judgement of the hypothesis; a candidate not fitted at all (early exit, no fold
    solutions) scored 0 by being unable to touch the gap, and is not retried."""
    from aerosim.gap.diagnose import retry_pool

    best = Score("unsteady_alphadot", "pitch", score=0.39, significant=True)
    astray = Score("vertical_gust", "pitch", score=-1.50, fold_parameters=[{"amplitude_m_s": -15.0}] * 2)
    unfitted = Score("mass_error", "pitch", score=0.0)
    slightly_worse = Score("wind_shear", "pitch", score=-0.001, fold_parameters=[{"dwn_dh": 0.0}] * 2)
    pool = retry_pool([best, astray, unfitted, slightly_worse], best, 0.07, {})
    assert pool == ["vertical_gust", "wind_shear"]
    assert retry_pool([best, Score("vertical_gust", "pitch", score=-1.5)], best, 0.07, {}) == []


def test_a_parameter_at_a_bound_of_zero_is_an_absent_part_not_a_nonphysical_value():
    """An actuator lag fitted with no transport delay (delay 0 s, its lower bound) is a pure
    first-order lag, which the physics allows; a lag time constant against the top of its range
    (0.2 s) or a vane scale error at its -0.3 limit is what the rule is for. Seen in the world of
    2026-12-20: the surface lag (0.05 s delay and 0.03 s lag) fitted as delay 1e-6 s, tau 0.058 s,
    held-out score 0.30, and was refused."""
    from aerosim.gap.which import at_absent_bound

    delay, tau = CANDIDATES_BY_NAME["actuator_lag"]
    assert at_absent_bound(1.3e-6, delay.lower, delay.upper, delay.upper - delay.lower)
    assert not at_absent_bound(0.1999, tau.lower, tau.upper, tau.upper - tau.lower)
    assert not at_absent_bound(-0.2999, -0.3, 0.3, 0.6)
    assert at_absent_bound(-1e-4, -10.0, 0.0, 10.0)        # a separated-flow lift loss of zero
    assert not at_absent_bound(0.05, delay.lower, delay.upper, delay.upper - delay.lower)


def test_a_retried_candidate_starts_from_its_earlier_solution_when_that_fits_better():
    """A pulse of unknown time on a residual: the grid's starts (10 s, 40 s) are far from the pulse
    at 27 s, the earlier round's solution is on it. The start is the earlier solution with its
    amplitude refitted by projection; without it, the grid's better point."""
    from aerosim.gap.candidates import CandidateParameter, Candidate, Context
    from aerosim.gap.which import _best_start

    t = np.arange(0.0, 50.0, 0.1)
    pulse = lambda a, t0: a * np.exp(-0.5 * ((t - t0) / 0.8) ** 2)   # noqa: E731

    class Pulse:      # what the fake problem's residual needs of an augmentation
        def __init__(self, theta):
            self.a, self.t0 = theta

    class FakeProblem:
        vehicle = None

        def residual(self, aug):
            return pulse(3.0, 27.0) - (pulse(aug.a, aug.t0) if aug is not None else 0.0)

    cand = Candidate("pulse", "event", "a pulse", (CandidateParameter("a", 0.0, -10, 10, 0.5, "m/s"),
                                                   CandidateParameter("t0", 10.0, 0, 50, 0.05, "s")),
                     lambda th, v: Pulse(th), linear=("a",),
                     grid=lambda c, ctx: [np.array([0.0, 10.0]), np.array([0.0, 40.0])])
    rows = np.ones(t.size, bool)
    lo, hi = cand.lower, cand.upper
    ctx = Context(None, t, np.full(t.size, "az"), pulse(3.0, 27.0), (0.0, 50.0), lambda x: x)
    assert _best_start(FakeProblem(), cand, ctx, rows, lo, hi)[1] in (10.0, 40.0)
    ctx.earlier = {"pulse": [np.array([-1.0, 27.1])]}
    start = _best_start(FakeProblem(), cand, ctx, rows, lo, hi)
    assert start[1] == 27.1 and abs(start[0] - 3.0) < 0.2     # its amplitude refitted, not carried

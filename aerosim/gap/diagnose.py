"""The diagnosis: where the gap lies, which unmodelled effect causes it, how far it shrinks.

:func:`diagnose` sees what a flight test gives — flight data, the vehicle, a parameter set — and
nothing else (the synthetic world's truth cannot be passed in). Steps:

0. step-1 reconstruction (:mod:`aerosim.ident.reconstruction`) for the replay's initial states and
   the coefficient residuals; the base replay; the derivative corrections of the axes the
   parameter set did not identify, refitted into the base (a parameter error is not an effect);
1. **where** (:mod:`.where`): residuals by time and regime, ranked gap regions, Mach x alpha map;
2. **which** (:mod:`.which`): every candidate of :mod:`.candidates` fitted and scored on held-out
   data; "none" when nothing is significant — or "unexplained" when the data hold more than the
   sensor noise allows (:mod:`.unexplained`: the gyros against the attitude, the residuals'
   high-frequency power), which no hypothesis of the library accounts for; "model_error_<axis>" (constant corrections of that
   axis's derivatives, :data:`.candidates.MODEL_ERRORS`) when the base model being off explains the
   gap better than any effect;
3. **how far**: the winner's amplitudes are fitted to convergence on every fold
   (:func:`.which.polish`; the ranking's fits stop at a looser tolerance), it joins the base model
   and is re-identified with it — its parameters and
   constant increments of the main derivatives of the axes it acts on fitted together on the same folds
   (:func:`.candidates.with_reidentification`; the identified derivatives had absorbed the effect
   while it was missing); the refitted base is kept if it predicts the held-out data significantly
   better than the effect alone (partial F test), else the base parameters stand. The held-out gap
   is measured before, with the effect alone and after re-identification (TIC and RMS per channel),
   and the remaining candidates are tried again against the new base, up to ``max_effects``
   (:func:`retry_pool`: those that fitted well in any earlier round, judged against the gap the
   accepted effects leave).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..envelope import beyond, envelope_of
from ..errors import AerosimError
from ..flightdata import FlightData
from ..ident.reconstruction import FlightPathReconstruction, ReconstructionSettings
from ..params import ParameterSet
from ..replay import tic
from ..vehicle import Vehicle
from ..workers import fork_map
from .candidates import (_LATERAL, CANDIDATES, LINEAR_INCREMENTS, MODEL_ERRORS, NONE, Context,
                         derivative_corrections, with_reidentification)
from .design import design_input
from .engine import GapReplay, compose
from .unexplained import evidence as unexplained_evidence
from .where import coefficient_residuals, gap_regions, replay_residuals, residual_map
from .which import (Problem, Score, _f, fit_candidate, inseparable, make_folds, partial_f, polish,
                    score_candidate)


#: Held-out score charged per fitted parameter when ranking (not when testing significance).
PARSIMONY = 0.002
#: How much better a sensor hypothesis must explain its own channels than a model one ahead of it.
SENSOR_MARGIN = 0.3


@dataclass
class Diagnosis:
    """What :func:`diagnose` found. ``summary()`` is the machine-readable form."""

    segment: tuple[float, float]
    folds: str
    regions: list[dict]
    residual_map: pd.DataFrame
    coefficient_residuals: pd.DataFrame
    replay_residuals: pd.DataFrame
    corrections: Score | None
    rounds: list[list[Score]]
    accepted: list[Score]
    reidentified: list[Score]                   # per accepted effect: it and the base refitted together
    gap_model: dict[str, dict[str, float]]      # the parameter set as given
    gap_before: dict[str, dict[str, float]]
    gap_after: dict[str, dict[str, float]]      # effects added (and re-identified where significant)
    gap_after_effect: dict[str, dict[str, float]]  # effects added, base held (before re-identification)
    heldout: pd.DataFrame = field(repr=False)   # time, channel, measured, before, after on held-out rows
    seconds: float = 0.0
    replays: int = 0
    excluded: dict[str, str] = field(default_factory=dict)   # candidates not offered, and why
    profile: list[dict] = field(default_factory=list)   # per stage: seconds, replay windows, JSBSim steps
    answer_set: list[dict] = field(default_factory=list)  # the first round's answer and those it cannot be told from
    unexplained: list[dict] = field(default_factory=list)  # what the data show beyond the sensor noise (.unexplained)
    outside_envelope: list[dict] = field(default_factory=list)  # where the flight leaves the identified envelope
    next_input: dict | None = None   # an ambiguous answer: the input that would separate it (.design)
    collapsed: list[dict] = field(default_factory=list)  # accepted effects the re-identification reduced to nothing

    @property
    def ambiguous(self) -> bool:
        """Whether the held-out data cannot tell the first round's answer from another significant one."""
        return len(self.answer_set) > 1

    @property
    def ranking(self) -> list[Score]:
        return self.rounds[0] if self.rounds else []

    @property
    def top(self) -> str:
        """The first round's answer: the best significant candidate — but ``unexplained`` when the
        data hold more than the sensor noise allows (:mod:`.unexplained`) and no effect (only the
        base model's corrections, or nothing) was significant; ``none`` when nothing was."""
        if self.accepted and self.accepted[0].name not in MODEL_ERRORS:
            gone = next((c for c in self.collapsed if c["effect"] == self.accepted[0].name), None)
            return gone["answer"] if gone is not None else self.accepted[0].name
        if self.unexplained:
            return "unexplained"
        return self.accepted[0].name if self.accepted else "none"

    def best_removal(self) -> dict[str, float]:
        """Per channel of the unexplained findings: the share of its held-out gap the best-scoring
        candidate (significant or not) removes."""
        best = next((s for s in self.ranking if s.name != "none" and s.channel_scores), None)
        if best is None:
            return {}
        return {u["channel"]: float(best.channel_scores.get(u["channel"], 0.0)) for u in self.unexplained}

    def summary(self) -> dict:
        return {
            "segment_s": list(self.segment), "folds": self.folds, "top": self.top,
            "answer_set": [{k: (v if isinstance(v, str) else _f(v)) for k, v in a.items()} for a in self.answer_set],
            "ambiguous": self.ambiguous,
            "accepted": [s.name for s in self.accepted],
            "reidentified": [s.as_dict() for s in self.reidentified],
            "regions": self.regions,
            "ranking": [s.as_dict() for s in self.ranking],
            "rounds": [[s.as_dict() for s in r] for r in self.rounds],
            "corrections": self.corrections.as_dict() if self.corrections is not None else None,
            "gap_model": self.gap_model, "gap_before": self.gap_before,
            "gap_after_effect": self.gap_after_effect, "gap_after": self.gap_after,
            "seconds": round(self.seconds, 2), "replay_windows_run": self.replays, "profile": self.profile,
            "not_offered": self.excluded,
            "unexplained": self.unexplained, "outside_envelope": self.outside_envelope,
            "next_input": self.next_input, "collapsed": self.collapsed,
        }


#: An accepted effect whose amplitudes all fall within this many standard deviations of zero once it
#: is refitted together with the base derivatives has collapsed.
COLLAPSE_SIGMAS = 2.0


def collapse(effect, reidentified: Score, sigmas: float = COLLAPSE_SIGMAS) -> dict | None:
    """"Your model is wrong here", not an effect: when the effect, refitted together with the base
    model's derivatives of its axes (the re-identification, significant on the held-out data), keeps
    none of its amplitude — each of them (:attr:`Candidate.linear`; every parameter of an effect
    that declares none) within ``sigmas`` of zero — the improvement came from the derivative
    corrections. Returns the finding (the answer: the base-model error of the effect's axes, and the
    corrections to re-identify, largest first) or None."""
    amplitudes = [n for n in effect.names if n in effect.linear] or list(effect.names)
    values = {n: (float(reidentified.parameters[n]), float(reidentified.std.get(n, float("inf")))) for n in amplitudes}
    if not all(abs(v) <= sigmas * sd for v, sd in values.values()):
        return None
    corrections = {n: (float(v), float(reidentified.std.get(n, float("nan"))))
                   for n, v in reidentified.parameters.items() if n not in effect.names}
    order = sorted(corrections, key=lambda n: -abs(corrections[n][0]) / max(corrections[n][1], 1e-300))
    lateral = {n for n, _, _ in _LATERAL}
    axis = effect.axes[0] if len(effect.axes) == 1 or not order else \
        ("lateral" if order[0] in lateral else "longitudinal")   # (of the most significant correction)
    return {"effect": effect.name, "answer": f"model_error_{axis}", "axes": list(effect.axes),
            "amplitudes": {n: list(v) for n, v in values.items()},
            "corrections": {n: list(corrections[n]) for n in order}, "sigmas": sigmas}


def offered(names: list[str], vehicle: Vehicle) -> tuple[list[str], dict[str, str]]:
    """The candidates of ``names`` the diagnosis may offer, and why the others are not: a
    candidate that would change a quantity ``vehicle.toml`` declares known (``[known] mass``,
    ``inertia``, ``cg``) cannot be the answer."""
    excluded = {}
    for n in names:
        clash = sorted(set(CANDIDATES[n].contradicts) & vehicle.known)
        if clash:
            excluded[n] = f"{vehicle.source or 'vehicle.toml'} [known] {', '.join(clash)} = true"
    return [n for n in names if n not in excluded], excluded


def default_segment(flight: FlightData) -> tuple[float, float]:
    """The part of the flight with at least 10 % of the peak dynamic pressure."""
    f = flight.frame
    if "qbar_pa" not in f.columns:
        t = f["time_s"].to_numpy()
        return float(t[0] + 1.0), float(t[-1] - 0.5)
    q = f["qbar_pa"].to_numpy()
    t = f["time_s"].to_numpy()
    ok = np.flatnonzero(q >= 0.1 * np.nanmax(q))
    return float(t[ok[0]] + 1.0), float(t[ok[-1]] - 0.5)


def _reconstruct(flight: FlightData, vehicle: Vehicle, start: float, end: float) -> pd.DataFrame:
    """Step 1 with a sheared wind: a replay started from a reconstruction whose wind lags the shear
    starts with the wrong sideslip (the vane bias takes up the difference); the gradients walk
    (``ReconstructionSettings.shear_walk``) so that a shear changing with altitude is followed."""
    t = flight.frame["time_s"]
    settings = ReconstructionSettings.for_vehicle(vehicle)
    settings.wind_shear = True
    rec = FlightPathReconstruction(vehicle, settings)
    return rec.run(flight, max(start - 1.0, float(t.iloc[0])), min(end + 0.5, float(t.iloc[-1]))).frame


def _gap(problem: Problem, sim: np.ndarray, rows: np.ndarray) -> dict[str, dict[str, float]]:
    """TIC and RMS per channel of simulated values ``sim`` (SI) on ``rows``."""
    out = {}
    meas = problem.measured
    for c in dict.fromkeys(problem.channel):
        sel = rows & (problem.channel == c)
        e = sim[sel] - meas[sel]
        out[c] = {"tic": tic(sim[sel], meas[sel]), "rms": float(np.sqrt(np.mean(e ** 2))) if e.size else float("nan")}
    return out


def diagnose(flight: FlightData, vehicle: Vehicle, params: ParameterSet, *, holdout: FlightData | None = None,
             split_s: float | None = None, start: float | None = None, end: float | None = None,
             candidates: list[str] | None = None, max_effects: int = 2, window_s: float = 4.0,
             block_s: float = 1.0, alpha: float = 0.01, min_score: float = 0.07,
             reconstruction: pd.DataFrame | None = None, refit_unidentified: bool = True,
             reidentify: bool = True, progress=None, workers: int | None = None, scheduler=None,
             design_next: bool = True) -> Diagnosis:
    """Diagnose the gap between ``flight`` and the replay of ``params`` (see the module docstring).

    holdout : a second flight: candidates are fitted on ``flight`` and scored on it
    split_s : fit before this time, score after (default: 2-fold CV over ``block_s`` blocks)
    candidates : names from :data:`CANDIDATES` (default: all)
    refit_unidentified : refit the derivatives of the axes ``params`` did not identify into the base first
    reidentify : refit the main derivatives of the axes an accepted effect acts on together with it (else the
        effect joins the base with the base held)
    progress : callable(message) for a line per stage and per candidate (with the time left)
    workers : processes the candidates are fitted on (default: up to 2); the answers do not depend on it
    scheduler : a Dask scheduler address or ``distributed.Client``: the candidates are fitted on that
        cluster instead (the same answers)
    design_next : when the first round's answer cannot be told from another (``answer_set``), design
        the input that would (:mod:`.design`; ``next_input``)
    """
    t_start = time.perf_counter()
    say = progress or (lambda msg: None)
    names = list(candidates or CANDIDATES)
    unknown = [n for n in names if n not in CANDIDATES]
    if unknown:
        raise AerosimError(f"unknown candidate effect(s) {', '.join(unknown)}; candidates are {', '.join(CANDIDATES)}")
    names, excluded = offered(names, vehicle)
    for n, why in excluded.items():
        say(f"not offered: {n} ({why})")
    seg0 = default_segment(flight)
    seg = (float(start if start is not None else seg0[0]), float(end if end is not None else seg0[1]))
    if split_s is not None and not seg[0] + window_s <= split_s <= seg[1] - window_s:
        raise AerosimError(f"--split {split_s:g} s must leave a window either side inside [{seg[0]:g}, {seg[1]:g}] s")
    say(f"step-1 reconstruction over {seg[0]:.1f}-{seg[1]:.1f} s")
    rec = reconstruction if reconstruction is not None else _reconstruct(flight, vehicle, *seg)
    engines = [GapReplay(flight, vehicle, params, seg[0], seg[1], rec, window_s, increments=LINEAR_INCREMENTS)]
    if holdout is not None:
        hseg = default_segment(holdout) if start is None else seg
        engines.append(GapReplay(holdout, vehicle, params, hseg[0], hseg[1], _reconstruct(holdout, vehicle, *hseg),
                                 window_s, increments=LINEAR_INCREMENTS))
    profile: list[dict] = []
    mark = {"t": time.perf_counter(), "runs": 0, "steps": 0}

    def stage(name: str) -> None:
        """Close the stage that ran since the last mark: its time, replay windows and JSBSim steps."""
        runs, steps = sum(e.runs for e in engines), sum(e.steps for e in engines)
        now = time.perf_counter()
        profile.append({"stage": name, "seconds": round(now - mark["t"], 3), "replays": runs - mark["runs"],
                        "steps": steps - mark["steps"]})
        mark.update(t=now, runs=runs, steps=steps)

    profile.append({"stage": "reconstruction", "seconds": round(mark["t"] - t_start, 3), "replays": 0, "steps": 0})
    try:
        problem = Problem(engines)
        folds = make_folds(problem, seg, split_s, block_s)
        held = folds.heldout
        sim_model = problem.simulated(problem.residual(None))
        corrections = None
        corr = derivative_corrections(params, vehicle) if refit_unidentified else None
        base_augs = []
        if corr is not None:
            say(f"refitting the derivatives of the axes the parameters did not identify ({len(corr.names)})")
            fit = fit_candidate(problem, corr, np.zeros(len(corr.names)), np.ones_like(held), corr.lower, corr.upper,
                                max_iter=3)
            corrections = Score(corr.name, corr.acts_on, dict(zip(corr.names, fit.theta.tolist())),
                                dict(zip(corr.names, fit.std.tolist())), {p.name: p.unit for p in corr.parameters})
            base_augs.append(corr.augmentation(fit.theta, vehicle))
            problem.set_base(compose(base_augs))
        stage("base replay and refit of the unidentified derivatives")
        say("where: residuals by time and regime")
        coef = coefficient_residuals(rec, flight, vehicle, params, *seg)
        outside = beyond(params.envelope, envelope_of(coef["mach"], coef["alpha_rad"], coef["beta_rad"],
                                                      coef["q_hat"], coef["de_rad"]))
        rep = replay_residuals(engines[0])
        beyond_noise = unexplained_evidence(flight, vehicle, rep, *seg)
        regions = gap_regions(coef, rep)
        rmap = residual_map(coef)
        r_base = problem.residual(None)
        sim_base = problem.simulated(r_base)
        mach = lambda t: np.interp(t, flight.frame["time_s"], flight.frame["mach"])  # noqa: E731
        rounds, accepted, reidentified = [], [], []
        answer_set: list[dict] = []
        next_input = None
        collapsed: list[dict] = []
        sim_effect = sim_after = sim_base
        pool = names
        pool_history: dict[str, float] = {}   # candidate -> its best share of the gap left, over the rounds
        earlier: dict[str, list[np.ndarray]] = {}   # candidate -> its fold solutions in that round
        for round_ in range(max(max_effects, 1)):
            ctx = Context(vehicle, problem.time, problem.channel, r_base, seg, mach, rec, dict(params.envelope),
                          dict(earlier))
            scores = _score_candidates(problem, pool, (r_base, folds, ctx, seg, len(names), alpha, min_score),
                                       workers, say, f"which (round {round_ + 1})", scheduler)
            for s in scores:
                s.heldout_simulated = problem.simulated(s.heldout_residual)
            stage(f"which, round {round_ + 1}: {len(pool)} candidates")
            scores = rank(scores)
            if round_ == 0:
                answer_set = inseparable(problem.time, held, r_base, scores)
                error = next((a["effect"] for a in answer_set if a["effect"] in MODEL_ERRORS), None)
                if outside and error is not None and error != answer_set[0]["effect"]:
                    # beyond the identified envelope the base model's error comes first (issue 22)
                    say(f"which: the flight leaves the identified envelope; {error} comes first")
                    scores = [s for s in scores if s.name == error] + [s for s in scores if s.name != error]
                    answer_set = inseparable(problem.time, held, r_base, scores)
                if len(answer_set) > 1 and design_next:
                    say(f"what to fly next: an input that tells {', '.join(a['effect'] for a in answer_set)} apart")
                    named = {s.name: s for s in scores}
                    chosen = [named[a["effect"]] for a in answer_set]
                    # in a process of its own: its replays leave this one's JSBSim state as it was
                    next_input = next(fork_map(lambda _: design_input(engines[0], vehicle, chosen, seg, say).as_dict(),
                                               [None], 1))[1]
                    stage("what to fly next: the input design")
            if scores and scores[0].significant and CANDIDATES[scores[0].name].linear_mask.any():
                say(f"how far: {scores[0].name}'s amplitudes fitted to convergence")
                scores[0] = polish(problem, CANDIDATES[scores[0].name], scores[0], r_base, folds, ctx, seg,
                                   len(names), alpha, min_score)
                scores[0].heldout_simulated = problem.simulated(scores[0].heldout_residual)
                stage(f"how far: {scores[0].name}'s amplitudes polished")
            rounds.append(_with_none(scores, Score("none", NONE.acts_on,
                                                   significant=not any(s.significant for s in scores))))
            best = scores[0] if scores and scores[0].significant else None
            if best is None:
                break
            accepted.append(best)
            effect = CANDIDATES[best.name]
            sim_effect = best.heldout_simulated
            if best.name in MODEL_ERRORS:
                say(f"how far: the base model's corrections ({best.name}) join it")
                base_augs.append(effect.augmentation(list(best.parameters.values()), vehicle))
                sim_after = sim_effect
            elif reidentify:
                say(f"how far: {best.name} joins the base model, re-identified with it")
                axes = derivative_corrections(params, vehicle, axes=effect.axes)
                joint = with_reidentification(effect, np.array(list(best.parameters.values())), axes)
                re = score_candidate(problem, joint, r_base, folds, ctx, seg, 1, alpha, 0.0)
                re.heldout_simulated = problem.simulated(re.heldout_residual)
                stage(f"how far: {best.name} re-identified")
                # the refitted derivatives must predict the held-out data significantly better than
                # the effect alone on the base as given; else the base parameters stand
                n_eff = problem.effective_samples(best.heldout_residual, held)
                re.f_statistic, re.p_value = partial_f(best.heldout_cost, re.heldout_cost,
                                                       len(joint.names) - len(effect.names), n_eff)
                re.significant = re.p_value < alpha
                reidentified.append(re)
                if re.significant:
                    base_augs.append(joint.augmentation(list(re.parameters.values()), vehicle))
                    sim_after = re.heldout_simulated
                    gone = collapse(effect, re)
                    if gone is not None:
                        collapsed.append(gone)
                        say(f"how far: {best.name} collapses once refitted with the {' and '.join(effect.axes)} "
                            f"derivatives (its amplitudes within {COLLAPSE_SIGMAS:g} sigma of zero): the "
                            "improvement is the derivatives', a base-model error")
                else:
                    say(f"how far: re-identifying with {best.name} does not predict better (p = {re.p_value:.2g}); "
                        "the base parameters stand")
                    base_augs.append(effect.augmentation(list(best.parameters.values()), vehicle))
                    sim_after = sim_effect
            else:
                say(f"how far: {best.name} joins the base model")
                base_augs.append(effect.augmentation(list(best.parameters.values()), vehicle))
                sim_after = sim_effect
            before = dict(pool_history)
            pool = retry_pool(scores, best, min_score, pool_history)
            for s in scores:
                if s.fold_parameters and pool_history.get(s.name, 0.0) > before.get(s.name, 0.0):
                    earlier[s.name] = [np.array([d[n] for n in CANDIDATES[s.name].names]) for d in s.fold_parameters]
            if round_ + 1 >= max_effects or not pool:
                break
            problem.set_base(compose(base_augs))
            r_base = problem.residual(None)
        gap_model = _gap(problem, sim_model, held)
        gap_before = _gap(problem, sim_base, held)
        gap_after = _gap(problem, sim_after, held)
        gap_after_effect = _gap(problem, sim_effect, held)
        heldout = pd.DataFrame({"time_s": problem.time, "channel": problem.channel, "heldout": held,
                                "measured": problem.measured, "model": sim_model, "before": sim_base,
                                "effect": sim_effect, "after": sim_after})
        replays = sum(e.runs for e in engines)
        stage("gaps before and after")
    finally:
        for e in engines:
            e.close()
    return Diagnosis(seg, folds.description, regions, rmap, coef, rep, corrections, rounds, accepted,
                     reidentified, gap_model, gap_before, gap_after, gap_after_effect, heldout, time.perf_counter() - t_start, replays,
                     excluded, profile, answer_set, beyond_noise, outside, next_input, collapsed)


def retry_pool(scores: list[Score], best: Score, min_score: float, history: dict[str, float] | None = None
               ) -> list[str]:
    """The candidates tried again against the base with ``best`` in it: every one significant in
    this round, and every one whose held-out score reaches half of ``min_score`` of the gap that
    ``best`` leaves, i.e. ``score / (1 - best.score) >= min_score / 2`` — a second effect's score in
    the first round is a share of a gap the first one dominates (a gust that removes 3 % of a gap
    of which the alpha-dot aerodynamics remove 60 % removes 7.5 % of the rest). ``history``
    (updated here) keeps each candidate's best such share over the rounds, so one that fitted well
    in an earlier round is retried in every later one. So is one whose fit predicts its held-out
    data worse than no fit at all (a negative score): it was not judged but led astray, its fit
    having chased the gap the first effect leaves in one fold's data (seen: a 1-cosine gust beside
    alpha-dot aerodynamics fitted as -15 m/s for 0.9 s at 42 s, score -1.50, and was never tried
    against the base with the alpha-dot terms in it)."""
    left = max(1.0 - best.score, 1e-9)
    history = {} if history is None else history
    for s in scores:
        if s.name != best.name:
            history[s.name] = max(history.get(s.name, 0.0), s.score / left)
    history.pop(best.name, None)
    fitted_well = {n for n, share in history.items() if share >= 0.5 * min_score}
    astray = {s.name for s in scores if s.score < 0 and s.fold_parameters}
    pool = [s.name for s in scores if s.name != best.name and (s.significant or s.name in fitted_well | astray)]
    return pool + sorted(fitted_well - {s.name for s in scores})


def _score_fresh(problem: Problem, name: str, args: tuple) -> tuple[Score, list[tuple[int, int]]]:
    """One candidate scored on freshly loaded aircraft, with the replay windows and JSBSim steps it took."""
    for e in problem.engines:
        e.reload()
    before = [(e.runs, e.steps) for e in problem.engines]
    s = score_candidate(problem, CANDIDATES[name], *args)
    return s, [(e.runs - r, e.steps - k) for e, (r, k) in zip(problem.engines, before)]


def _dask_map(scheduler, problem: Problem, pool: list[str], args: tuple):
    """``(index, _score_fresh(...))`` per candidate as it finishes on a Dask cluster (the problem
    sent once to every worker)."""
    from ..workers import dask_client

    with dask_client(scheduler) as client:
        from distributed import as_completed

        shared = client.scatter((problem, args), broadcast=True)
        futures = {client.submit(lambda pa, n: _score_fresh(pa[0], n, pa[1]), shared, n, pure=False): i
                   for i, n in enumerate(pool)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()


def _score_candidates(problem: Problem, pool: list[str], args: tuple, workers: int | None, say,
                      label: str, scheduler=None) -> list[Score]:
    """Every candidate of ``pool`` scored, in ``pool``'s order, on up to ``workers`` processes
    (or on the Dask cluster of ``scheduler``: an address or a ``distributed.Client``).

    Each candidate is scored in a process forked for it from this one once the problem is ready
    (or on a Dask worker the problem was sent to), on a freshly loaded aircraft, so each starts
    from the same base model, folds and JSBSim state: the scores do not depend on the order the
    candidates run in, on ``workers`` or on where they run. One line per finished candidate, with
    the time spent and an estimate of the time left.
    """
    import os

    workers = min(2, os.cpu_count() or 1) if workers is None else max(int(workers), 1)
    t0 = time.perf_counter()
    if scheduler is not None:
        results = _dask_map(scheduler, problem, pool, args)
    else:
        results = fork_map(lambda name: _score_fresh(problem, name, args), pool, workers)
    got: dict[int, Score] = {}
    for i, (s, runs) in results:
        for e, (r, k) in zip(problem.engines, runs):
            e.runs += r
            e.steps += k
        got[i] = s
        spent = time.perf_counter() - t0
        say(f"{label}: {pool[i]} [{len(got)}/{len(pool)}], {spent:.0f} s, about "
            f"{spent / len(got) * (len(pool) - len(got)):.0f} s left")
    # what runs here next (the winner's polish, its re-identification) starts from freshly loaded
    # aircraft too: in a daemonic worker (a Dask or pool worker) the candidates ran here, one after
    # the other, and left their 1e-12-sized traces, which forked ones do not
    for e in problem.engines:
        e.reload()
    return [got[i] for i in range(len(pool))]


def rank(scores: list[Score]) -> list[Score]:
    """Significant candidates first, by held-out score less a small parsimony charge per parameter
    (of two that predict equally well, the simpler first); then the others by score.

    A sensor's error can only explain its own channels, and does so when it is the cause: a model
    hypothesis stays ahead of a significant sensor hypothesis only if it explains that sensor's
    channels nearly as well (within ``SENSOR_MARGIN``) — one that improves the other channels while
    leaving the sensor's gap is not the explanation of what the sensor shows.
    """
    key = lambda s: s.score - PARSIMONY * len(s.parameters)  # noqa: E731
    sig = sorted([s for s in scores if s.significant], key=key, reverse=True)
    rest = sorted([s for s in scores if not s.significant], key=lambda s: s.score, reverse=True)
    sensors = {n: CANDIDATES[n].sensor_channels for n in CANDIDATES}
    moved = True
    while moved:
        moved = False
        for i in range(len(sig) - 1):
            m, s = sig[i], sig[i + 1]
            chans = sensors.get(s.name, ())
            if chans and not sensors.get(m.name, ()):
                own = max(s.channel_scores.get(c, 0.0) for c in chans)
                theirs = max(m.channel_scores.get(c, 0.0) for c in chans)
                if own - theirs > SENSOR_MARGIN:
                    sig[i], sig[i + 1] = s, m
                    moved = True
    return sig + rest


def _with_none(scores: list[Score], none: Score) -> list[Score]:
    """The ranking with ``none`` placed after the significant candidates."""
    k = sum(1 for s in scores if s.significant)
    return scores[:k] + [none] + scores[k:]

"""The diagnosis benchmark: withheld-effect flights from the world, diagnosed, then scored.

The only part of :mod:`aerosim.gap` that touches :mod:`aerosim.world`, and only to create flights
and to score the answers afterwards. Protocol, per run (``seed``):

1. the reference model: the two-step identification (:func:`aerosim.ident.identify_flight`) of a
   DTFT1 flight with no effect but light turbulence (seed + 1000) — a model that is as good as
   the structured model and the flight test allow, and knows nothing of the effects;
2. one DTFT1 flight per scenario, each effect present in the truth and absent from the model,
   sensor noise and light turbulence on, its own seed (seed + scenario index), plus a null
   scenario with no effect;
3. :func:`aerosim.gap.diagnose` of each flight with the reference model (it never sees the truth);
4. scoring: the top-ranked answer against the effect each scenario withheld.

The flow-separation scenario flies the quasi-steady stall manoeuvre instead of DTFT1
(:data:`MISSION`), diagnosed with the same DTFT1 reference model. ``--extended`` adds effects no
hypothesis describes (:data:`OUT_OF_LIBRARY`, right answer "unexplained"), in-library effects in
another form than their hypotheses (:data:`MISSPECIFIED`) and further null flights
(:data:`NULLS`), and flights under real flight-test hardships (:data:`HARDSHIP`: no GPS, a heading
through north, a late start, a trim change, a speed drift, lateral loops open), each scored apart
from the suite's top-1 accuracy.

Effects use the world's default parameters except ``control_nonlinearity``, whose default
saturation scale (10 deg) changes the effectiveness by < 1 % at DTFT1's deflections (under 1.5 deg):
the suite uses 2.5 deg, which an engineer would call a strongly non-linear control; and
``gyro_saturation``, whose default 2.5 deg/s range the DTFT1 pull-out's pitch rate (2.66 deg/s at
its peak) exceeds for a moment only: the suite uses 2 deg/s, clipped for a third of the segment.

The world's ``actuator`` effect (slower command-to-ram dynamics) sits behind the surface
position sensors, so a replay driven by the measured positions cannot see it: its right answer is
"none" (or "the model is wrong here", :data:`NO_EFFECT`), and it is in the suite to show that. The held-out TIC shrink of a scenario is taken on the
TIC its effect added (over the null flight's) that the accepted effect removes, summed over the
channels the model predicts well in the null flight (TIC < 0.1) and the effect clearly degrades
(TIC above 1.5 times the null's): sum(before - after) / sum(before - null).
"""

from __future__ import annotations

import os
import time
from concurrent.futures import as_completed
from pathlib import Path

import numpy as np

from ..workers import process_pool
from .candidates import MODEL_ERRORS

#: The answers that name no effect: nothing significant, or the base model off (the reference model
#: carries at their preflight values the parameters its flight did not identify, and the world's
#: truth is off the preflight everywhere).
NO_EFFECT = ("none",) + tuple(MODEL_ERRORS)
#: scenario -> (world effect specs, candidate names that are a right answer)
SCENARIOS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "null": ((), NO_EFFECT),
    "unsteady": (("unsteady",), ("unsteady_alphadot", "unsteady_betadot")),
    "wake_lag": (("wake_lag",), ("wake_lag",)),
    "transonic_break": (("transonic_break",), ("transonic_break",)),
    "control_nonlinearity": (("control_nonlinearity=2.5",), ("control_nonlinearity",)),
    "surface_lag": (("surface_lag",), ("actuator_lag",)),
    "air_data": (("air_data",), ("alpha_vane_bias_scale", "beta_vane_bias_scale", "air_data_delay")),
    "cg_offset": (("cg_offset",), ("cg_offset",)),
    "mass_error": (("mass_error",), ("mass_error",)),
    "wind": (("wind",), ("wind_shear", "wind_layer")),
    "gust": (("gust",), ("vertical_gust",)),
    "parachute": (("parachute",), ("external_event",)),
    "actuator_behind_sensors": (("actuator",), NO_EFFECT),
    "flow_separation": (("flow_separation",), ("flow_separation",)),
}
#: Effects outside the candidate library (:mod:`aerosim.world.effects`' ``structure`` and ``sensor``
#: categories, and floating elevons), run with ``--extended``: the right answer is "unexplained"
#: (:mod:`.unexplained`); they are scored apart from the suite's top-1 accuracy, with what was
#: answered.
OUT_OF_LIBRARY: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "structural_mode": (("structural_mode",), ("unexplained",)),
    "gyro_saturation": (("gyro_saturation=2.0",), ("unexplained",)),
    "surface_float": (("surface_float",), ("unexplained",)),
}
#: In-library effects in another form than their hypotheses (run with ``--extended``): Wagner's
#: indicial build-up of lift (two exponentials) for the one-lag and alpha-dot hypotheses, a
#: ramp-and-hold gust for the 1-cosine one, alpha-dot aerodynamics built up through a second-order
#: lag for the instantaneous alpha-dot terms, free play and a second-order linkage for the
#: delay-and-first-order actuator lag, (on the stall manoeuvre) a separation point with an
#: error-function static characteristic and one time constant for the tanh one with two, a
#: transonic break skewed in Mach (half-cosine rise, exponential recovery) for the Gaussian one, a
#: piecewise-linear loss of control effectiveness beyond a knee for s tanh(d/s), vanes with
#: second-order dynamics and an upwash that follows the lift for bias, scale and delay, a CG moved
#: by sloshing liquid ballast for a fixed offset, a jet-like wind layer for a linear shear, and a
#: drogue opening (inflation, opening shock, steady drag, along the flow from a point aft of the
#: CG) for a body-axis force pulse. The world's rate-limited actuators were tried as a further form
#: and left out: the flight control cannot fly DTFT1 with a rate limit its segment would reach.
MISSPECIFIED: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "indicial_lag": (("indicial_lag",), ("wake_lag", "unsteady_alphadot")),
    "gust_ramp": (("gust_ramp",), ("vertical_gust",)),
    "unsteady_lagged": (("unsteady_lagged",), ("unsteady_alphadot", "unsteady_betadot", "wake_lag")),
    "surface_backlash": (("surface_backlash",), ("actuator_lag",)),
    "flow_separation_erf": (("flow_separation_erf",), ("flow_separation",)),
    "transonic_skewed": (("transonic_skewed",), ("transonic_break",)),
    "control_knee": (("control_knee",), ("control_nonlinearity",)),
    "vane_dynamics": (("vane_dynamics",), ("alpha_vane_bias_scale", "beta_vane_bias_scale", "air_data_delay")),
    "cg_slosh": (("cg_slosh",), ("cg_offset",)),
    "wind_jet": (("wind_jet",), ("wind_shear", "wind_layer")),
    "drogue_snatch": (("drogue_snatch",), ("external_event",)),
}
#: Null flights beyond the suite's DTFT1 one, run with ``--extended``: DTFT1 in calm air, DTFT2,
#: the stall manoeuvre, each with the whole library and the DTFT1 reference model (the last two
#: fly beyond its identified envelope); the right answer names no effect.
NULLS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "null_calm": ((), NO_EFFECT), "null_dtft2": ((), NO_EFFECT), "null_stall": ((), NO_EFFECT)}
#: Two withheld effects in one flight (run with ``--extended``), diagnosed with up to two effects:
#: scenario -> (world effect specs, every right answer), and :data:`TWO_EFFECT_RIGHT` the right
#: answers of each effect; "both found" when the accepted effects name one of each.
TWO_EFFECT: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "two_unsteady_gust": (("unsteady", "gust"), ("unsteady_alphadot", "unsteady_betadot", "vertical_gust")),
    "two_surface_lag_air_data": (("surface_lag", "air_data"),
                                 ("actuator_lag", "alpha_vane_bias_scale", "beta_vane_bias_scale", "air_data_delay")),
    "two_control_wind": (("control_nonlinearity=2.5", "wind"), ("control_nonlinearity", "wind_shear", "wind_layer")),
}
TWO_EFFECT_RIGHT: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "two_unsteady_gust": (("unsteady_alphadot", "unsteady_betadot"), ("vertical_gust",)),
    "two_surface_lag_air_data": (("actuator_lag",), ("alpha_vane_bias_scale", "beta_vane_bias_scale", "air_data_delay")),
    "two_control_wind": (("control_nonlinearity",), ("wind_shear", "wind_layer")),
}
#: Scenarios flown without the suite's light turbulence.
CALM = ("null_calm",)
#: In-library effects flown on DTFT2 (run with ``--extended``; each with its own DTFT2 null flight),
#: diagnosed with the DTFT1 reference model: a longer, faster flight with an alpha sweep and turns.
DTFT2_EFFECTS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "unsteady_dtft2": (("unsteady",), ("unsteady_alphadot", "unsteady_betadot")),
    "cg_offset_dtft2": (("cg_offset",), ("cg_offset",)),
}
#: Flights under real flight-test hardships (:mod:`aerosim.world.hardships`, run with ``--extended``):
#: no GPS, a heading through north, a record that starts in the middle of the flight, a trim change
#: mid-record, a slow speed drift, lateral loops open (small lateral oscillations, no lateral
#: input); the right answer is that of the same flight without them.
HARDSHIP: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "null_no_gps_late_start": ((), NO_EFFECT),
    "null_trim_drift_lateral": ((), NO_EFFECT),
    "unsteady_no_gps_heading": (("unsteady",), ("unsteady_alphadot", "unsteady_betadot")),
    "control_trim_lateral": (("control_nonlinearity=2.5",), ("control_nonlinearity",)),
}
#: Each hardship scenario's hardships.
HARDSHIPS_OF: dict[str, tuple[str, ...]] = {
    "null_no_gps_late_start": ("no_gps", "late_start", "heading_wrap"),
    "null_trim_drift_lateral": ("trim_change", "speed_drift", "lateral_free"),
    "unsteady_no_gps_heading": ("no_gps", "heading_wrap", "late_start"),
    "control_trim_lateral": ("trim_change", "speed_drift", "lateral_free"),
}
#: A hardship scenario flies the seed of the scenario it is that flight of (the same noise and
#: turbulence), so that the two differ by the hardships alone.
PAIRED = {"null_no_gps_late_start": "null", "null_trim_drift_lateral": "null",
          "unsteady_no_gps_heading": "unsteady", "control_trim_lateral": "control_nonlinearity"}
#: Every scenario; a scenario's flight seed is the run's seed plus its place here (its pair's, :data:`PAIRED`).
ALL_SCENARIOS = {**SCENARIOS, **OUT_OF_LIBRARY, **NULLS, **MISSPECIFIED, **TWO_EFFECT, **HARDSHIP, **DTFT2_EFFECTS}
BACKGROUND = ("turbulence=1",)
SEGMENT = (17.0, 45.0)
#: Scenarios flown on another mission than DTFT1, with their diagnosis segment: flow separation
#: needs the quasi-steady stall manoeuvre (alpha 5 -> 16 -> 5 deg; DTFT1 stays near 7 deg).
MISSION = {"flow_separation": ("stall", (28.0, 72.0)), "null_stall": ("stall", (28.0, 72.0)),
           "null_dtft2": ("dtft2", (30.0, 90.0)), "unsteady_dtft2": ("dtft2", (30.0, 90.0)),
           "cg_offset_dtft2": ("dtft2", (30.0, 90.0)), "flow_separation_erf": ("stall", (28.0, 72.0))}


def reference_model(seed: int, out: Path):
    """The identified reference parameter set (cached in ``out``)."""
    from ..ident.postflight import identify_flight
    from ..params import ParameterSet
    from ..vehicle import Vehicle
    from ..world.flight import FTB1, fly

    path = out / f"reference_seed{seed}.json"
    if path.exists():
        return ParameterSet.load(path)
    vehicle = Vehicle.load(FTB1)
    prior = ParameterSet.load(Path(FTB1) / "params" / "preflight.json")
    flight = fly("dtft1", BACKGROUND, seed=seed + 1000)
    params = identify_flight(flight.measured, vehicle, prior).params
    params.name = f"identified on a clean DTFT1 flight (seed {seed + 1000})"
    params.save(path)
    return params


def _prepare_scenario(args) -> dict:
    """A scenario's measured flight (and, on another mission, its own null flight), each with the
    step-1 reconstruction the diagnosis starts from: what does not need the reference model, so
    that it runs while the reference is identified."""
    name, index, seed = args
    from ..vehicle import Vehicle
    from ..world.flight import FTB1, fly
    from .diagnose import _reconstruct

    t0 = time.perf_counter()
    effects, _ = ALL_SCENARIOS[name]
    mission, segment = MISSION.get(name, ("dtft1", SEGMENT))
    vehicle = Vehicle.load(FTB1)
    background = () if name in CALM else BACKGROUND
    hardships = HARDSHIPS_OF.get(name, ())
    out = {"vehicle_dir": str(FTB1),
           "flight": fly(mission, effects + background, seed=seed + index, hardships=hardships).measured}
    out["reconstruction"] = _reconstruct(out["flight"], vehicle, *segment)
    if _own_null(name):
        out["null_flight"] = fly(mission, BACKGROUND, seed=seed + index).measured
        out["null_reconstruction"] = _reconstruct(out["null_flight"], vehicle, *segment)
    out["seconds"] = time.perf_counter() - t0
    return out


def _own_null(name: str) -> bool:
    """Whether a scenario flies its own null flight: an effect on another mission than DTFT1."""
    return MISSION.get(name, ("dtft1",))[0] != "dtft1" and bool(set(ALL_SCENARIOS[name][1]) - set(NO_EFFECT))


def _run_scenario(args, prepared: dict | None = None) -> dict:
    """One scenario's diagnosis (``args``: name, index, seed, the reference set as a dict;
    ``prepared``: its :func:`_prepare_scenario`, made here when not given)."""
    name, index, seed, reference = args
    from ..params import ParameterSet
    from ..vehicle import Vehicle
    from .diagnose import diagnose

    effects, right = ALL_SCENARIOS[name]
    t0 = time.perf_counter()
    prepared = prepared if prepared is not None else _prepare_scenario((name, index, seed))
    mission, segment = MISSION.get(name, ("dtft1", SEGMENT))
    # the diagnosis sees the measured flights, their reconstructions and the vehicle, not the world
    vehicle, ref = Vehicle.load(prepared["vehicle_dir"]), ParameterSet.from_dict(reference)
    # the scenarios run side by side on the cores; within one, its candidates one at a time
    d = diagnose(prepared["flight"], vehicle, ref, start=segment[0], end=segment[1],
                 max_effects=2 if name in TWO_EFFECT else 1, workers=1, reconstruction=prepared["reconstruction"],
                 design_next=False)
    accepted = [s.name for s in d.accepted]
    top = d.ranking[0] if d.ranking else None
    own_null = None
    if _own_null(name):  # its own null flight, whole library: the TIC the effect added, and a false alarm
        n = diagnose(prepared["null_flight"], vehicle, ref, start=segment[0], end=segment[1], max_effects=1,
                     workers=1, reconstruction=prepared["null_reconstruction"], design_next=False)
        own_null = {"gap_before": n.gap_before, "top": n.top}
    return {"scenario": name, "effects": list(effects), "hardships": list(HARDSHIPS_OF.get(name, ())),
            "seed": seed + index, "right_answers": list(right),
            "top": d.top, "correct": d.top in right, "accepted": accepted,
            "accepted_parameters": {s.name: s.parameters for s in d.accepted},
            "both_found": (all(any(a in r for a in accepted) for r in TWO_EFFECT_RIGHT[name])
                           if name in TWO_EFFECT else None),
            "answer_set": [a["effect"] for a in d.answer_set],
            "answer_set_leads": {a["effect"]: [a["lead"], a["lead_se"]] for a in d.answer_set[1:]},
            "correct_in_set": d.ambiguous and d.top not in right and any(a["effect"] in right for a in d.answer_set),
            "top_score": top.score if top is not None else 0.0,
            "top_significant": bool(top.significant) if top is not None else False,
            "top_parameters": top.parameters if top is not None else {},
            "ranking": [(s.name, round(s.score, 4), s.significant) for s in d.ranking[:5]],
            "scores": [s.as_dict() for s in d.ranking],
            "gap_before": d.gap_before, "gap_after": d.gap_after, "gap_after_effect": d.gap_after_effect,
            "mission": mission, "own_null": own_null, "unexplained": d.unexplained,
            "diagnosis_seconds": d.seconds, "seconds": time.perf_counter() - t0 + prepared["seconds"]}


def run_benchmark(out_dir, seed: int = 0, scenarios=None, workers: int | None = None, progress=None,
                  scheduler=None) -> dict:
    """Run the suite and return the summary (also written to ``out_dir``): the scenarios side by
    side on a local process pool of ``workers``, or on a Dask cluster (``scheduler``: an address or
    a ``distributed.Client``); each scenario is a pure function of its name, seed and the reference
    parameter set, so the answers are the same either way."""
    names = list(scenarios or SCENARIOS)
    unknown = [n for n in names if n not in ALL_SCENARIOS]
    if unknown:
        from ..errors import AerosimError

        raise AerosimError(f"unknown benchmark scenario(s) {', '.join(unknown)}; the suite has "
                           f"{', '.join(ALL_SCENARIOS)}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    say = progress or (lambda msg: None)
    t0 = time.perf_counter()
    # a scenario's flight seed is seed + its (or its pair's) place in ALL_SCENARIOS: a subset flies the same flights
    jobs = [(n, list(ALL_SCENARIOS).index(PAIRED.get(n, n)), seed) for n in names]
    # the long ones first (another mission: a longer record and its own null flight), so that no
    # core waits alone for one at the end; the rows come back in the suite's order
    order = sorted(range(len(jobs)), key=lambda i: jobs[i][0] not in MISSION)
    got: dict[int, dict] = {}

    def done(i, row):
        got[i] = row
        say(f"{row['scenario']:24s} top {row['top']:22s} score {row['top_score']:.3f} "
            f"{'right' if row['correct'] else 'WRONG'} ({row['seconds']:.0f} s)")

    # either way, the flights and their reconstructions are made on the workers while this process
    # identifies the reference
    said = ("reference model: identifying a clean DTFT1 flight (the scenarios' flights and "
            "reconstructions alongside)")
    if scheduler is not None:
        from ..workers import dask_client

        with dask_client(scheduler) as client:
            from distributed import as_completed as dask_completed

            prepared = {i: client.submit(_prepare_scenario, jobs[i], pure=False) for i in order}
            say(said)
            reference = reference_model(seed, out).to_dict()
            # (a future as an argument: the scenario runs where its flights are, once they are made)
            futures = {client.submit(_run_scenario, jobs[i] + (reference,), prepared[i], pure=False): i
                       for i in order}
            for fut in dask_completed(list(futures)):
                done(futures[fut], fut.result())
    else:
        workers = workers or min(len(jobs), os.cpu_count() or 1)
        with process_pool(workers) as pool:
            prepared = {i: pool.submit(_prepare_scenario, jobs[i]) for i in order}
            say(said)
            reference = reference_model(seed, out).to_dict()
            futures = {pool.submit(_run_scenario, jobs[i] + (reference,), prepared[i].result()): i for i in order}
            for fut in as_completed(futures):
                done(futures[fut], fut.result())
    rows = [got[i] for i in range(len(jobs))]
    null = next((r for r in rows if r["scenario"] == "null"), None)
    for r in rows:
        ref = r["own_null"] if r.get("own_null") else _hardship_null(r, rows) or null
        r["tic_channel"], r["tic_before"], r["tic_after"], r["tic_shrink"] = _shrink(r, ref)
        r["tic_shrink_effect"] = _shrink(r, ref, "gap_after_effect")[3]
        # an effect that adds no TIC over the null's (x 1.5) on any channel the model predicts well
        # is invisible in the replay: "none" is then no failure of the diagnosis (still counted wrong)
        r["visible"] = (r["tic_channel"] is not None
                        if set(r["right_answers"]) - set(NO_EFFECT) - {"unexplained"} else None)
    library = [r for r in rows if r["scenario"] in SCENARIOS]
    effect_rows = [r for r in library if set(r["right_answers"]) - set(NO_EFFECT)]
    shrinks = [r["tic_shrink"] for r in effect_rows if r["tic_shrink"] is not None]
    shrinks_effect = [r["tic_shrink_effect"] for r in effect_rows if r["tic_shrink_effect"] is not None]
    summary = {
        "seed": seed, "scenarios": len(library), "segment_s": list(SEGMENT), "background": list(BACKGROUND),
        "top1_accuracy": float(np.mean([r["correct"] for r in library])) if library else None,
        # effects outside the library: what the diagnosis answered (the right answer: "unexplained")
        "out_of_library": _answers(rows, OUT_OF_LIBRARY),
        # in-library effects in other forms: the share answered right
        "misspecified": _answers(rows, MISSPECIFIED), "misspecified_top1": _share(rows, MISSPECIFIED),
        # two effects in one flight: what was accepted, and the share where both were found
        "two_effect": _answers(rows, TWO_EFFECT, "accepted"), "two_effect_both_found": _share(rows, TWO_EFFECT, "both_found"),
        # in-library effects on DTFT2: what was answered, and the share answered right
        "dtft2_effects": _answers(rows, DTFT2_EFFECTS), "dtft2_effects_right": _share(rows, DTFT2_EFFECTS),
        # under flight-test hardships: what was answered, and the share answered right
        "hardships": _answers(rows, HARDSHIP), "hardships_right": _share(rows, HARDSHIP),
        # the further nulls: what they were answered, and those that named an effect
        "extended_nulls": _answers(rows, NULLS),
        "extended_null_false_alarms": {r["scenario"]: r["top"] for r in rows
                                       if r["scenario"] in NULLS and r["top"] not in NO_EFFECT},
        # a miss whose reported answer set (top candidates the held-out data cannot tell apart) holds the truth
        "ambiguous_set_holds_truth": [r["scenario"] for r in rows if r.get("correct_in_set")],
        # a false alarm names an effect where none was withheld ("the model is wrong here" is not one)
        "null_false_alarm": bool(null["top"] not in NO_EFFECT) if null is not None else None,
        "own_null_false_alarms": {r["scenario"]: r["own_null"]["top"] for r in rows
                                  if r.get("own_null") and r["own_null"]["top"] not in NO_EFFECT},
        "invisible_effects": [r["scenario"] for r in rows if r["visible"] is False],
        "median_tic_shrink": float(np.median(shrinks)) if shrinks else None,
        "median_tic_shrink_effect_only": float(np.median(shrinks_effect)) if shrinks_effect else None,
        "wall_seconds": time.perf_counter() - t0,
        "median_diagnosis_seconds": float(np.median([r["diagnosis_seconds"] for r in rows])) if rows else None,
        "rows": rows,
    }
    return summary


def _answers(rows: list[dict], group: dict, key: str = "top") -> dict:
    """What each scenario of ``group`` in the run was answered (``key``: its top answer, or what it accepted)."""
    return {r["scenario"]: r[key] for r in rows if r["scenario"] in group}


def _share(rows: list[dict], group: dict, key: str = "correct") -> float | None:
    """The share of ``group``'s scenarios in the run whose ``key`` holds (None: none of them ran)."""
    flags = [r[key] for r in rows if r["scenario"] in group]
    return float(np.mean(flags)) if flags else None


def _hardship_null(row: dict, rows: list[dict]) -> dict | None:
    """A hardship scenario's null: the null flight of the run under the same hardships (the TIC the
    hardships add is not the effect's), or None."""
    if not row.get("hardships"):
        return None
    return next((x for x in rows if x["scenario"] in HARDSHIP and not set(x["right_answers"]) - set(NO_EFFECT)
                 and set(x["hardships"]) == set(row["hardships"])), None)


def _shrink(row: dict, null: dict | None, after_key: str = "gap_after"):
    """How much of the TIC its effect added the accepted effect removes:
    sum(before - after) / sum(before - null) over the channels the model predicts well in the null
    flight (TIC < 0.1) that the effect clearly degrades (TIC above 1.5 times the null's).
    Also the channel it disturbed most, with its TIC before and after."""
    before, after = row["gap_before"], row[after_key]
    ref = null["gap_before"] if null is not None else {c: {"tic": 0.0} for c in before}
    num = den = 0.0
    worst, excess = None, 0.0
    for c in before:
        b, a, n0 = before[c]["tic"], after[c]["tic"], ref.get(c, {}).get("tic")
        # the channels the model predicts well in the null flight, which the effect clearly degrades
        if None in (b, a, n0) or not all(np.isfinite([b, a, n0])) or n0 >= 0.1 or b <= 1.5 * n0:
            continue
        num += b - a
        den += b - n0
        if b - n0 > excess:
            worst, excess = c, b - n0
    if worst is None or den <= 0:
        return None, None, None, None
    return worst, before[worst]["tic"], after[worst]["tic"], num / den


def summary_mission(scenario: str) -> str:
    return MISSION.get(scenario, ("dtft1", SEGMENT))[0]


def table(summary: dict) -> str:
    """The benchmark as a Markdown table."""
    lines = ["| scenario | withheld | top-ranked | score | right | most disturbed channel | its held-out TIC before → after "
             "| TIC shrink, effect added | re-identified |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in summary["rows"]:
        shrink = f"{100 * r['tic_shrink']:.0f} %" if r["tic_shrink"] is not None else "—"
        shrink_e = f"{100 * r['tic_shrink_effect']:.0f} %" if r.get("tic_shrink_effect") is not None else "—"
        tics = f"{r['tic_before']:.4f} → {r['tic_after']:.4f}" if r["tic_before"] is not None else "—"
        top = r["top"] + (f" (not separable from {', '.join(r['answer_set'][1:])})" if len(r.get("answer_set", [])) > 1 else "")
        right = "yes" if r["correct"] else ("in the answer set" if r.get("correct_in_set") else
                                            "**no** (invisible)" if r.get("visible") is False else "**no**")
        lines.append(f"| {r['scenario']} | {', '.join(r['effects']) or '—'} | {top} | {r['top_score']:.3f} | "
                     f"{right} | {r['tic_channel'] or '—'} | {tics} | {shrink_e} | {shrink} |")
    for scen, top in (summary.get("own_null_false_alarms") or {}).items():
        lines.append(f"| {scen}, own null ({summary_mission(scen)} without the effect, whole library) | — | {top} | "
                     f"| {'yes' if top == 'none' else '**no**'} | | | | |")
    ool = summary.get("out_of_library") or {}
    if ool:
        lines.append(f"\nout of the library (right answer: unexplained): "
                     f"{sum(top == 'unexplained' for top in ool.values())} of {len(ool)} unexplained; answered "
                     + ", ".join(f"{scen}: {top}" for scen, top in ool.items()))
    mis = summary.get("misspecified") or {}
    if mis:
        lines.append(f"\nin-library effects in other forms: {100 * (summary.get('misspecified_top1') or 0):.0f} % "
                     "right; answered " + ", ".join(f"{scen}: {top}" for scen, top in mis.items()))
    two = summary.get("two_effect") or {}
    if two:
        lines.append(f"\ntwo effects in one flight (up to two accepted): both found in "
                     f"{100 * (summary.get('two_effect_both_found') or 0):.0f} %; accepted "
                     + ", ".join(f"{scen}: {' + '.join(acc) or 'none'}" for scen, acc in two.items()))
    d2 = summary.get("dtft2_effects") or {}
    if d2:
        lines.append(f"\nin-library effects on DTFT2 (DTFT1 reference model): "
                     f"{100 * (summary.get('dtft2_effects_right') or 0):.0f} % right; answered "
                     + ", ".join(f"{scen}: {top}" for scen, top in d2.items()))
    hard = summary.get("hardships") or {}
    if hard:
        lines.append(f"\nunder flight-test hardships: {100 * (summary.get('hardships_right') or 0):.0f} % right; answered "
                     + ", ".join(f"{scen} ({' + '.join(HARDSHIPS_OF[scen])}): {top}" for scen, top in hard.items()))
    nulls = summary.get("extended_nulls") or {}
    if nulls:
        lines.append("\nfurther nulls (whole library, DTFT1 reference model): "
                     + ", ".join(f"{scen}: {top}" for scen, top in nulls.items())
                     + f"; false alarms: {len(summary.get('extended_null_false_alarms') or {})}")
    acc = summary["top1_accuracy"]
    lines += ["", f"top-1 accuracy {100 * (acc or 0):.0f} % over {summary['scenarios']} in-library scenarios "
              f"(misses whose answer set holds the truth: {', '.join(summary.get('ambiguous_set_holds_truth') or []) or 'none'}); "
              f"false alarm on the null scenario: {'yes' if summary['null_false_alarm'] else 'no'}; "
              f"effects invisible in the replay (no channel's held-out TIC above 1.5 x the null's): "
              f"{', '.join(summary.get('invisible_effects') or []) or 'none'}; "
              f"median held-out TIC shrink {100 * (summary['median_tic_shrink'] or 0):.0f} % re-identified "
              f"({100 * (summary.get('median_tic_shrink_effect_only') or 0):.0f} % with the effect alone); "
              f"wall time {summary['wall_seconds']:.0f} s"]
    return "\n".join(lines) + "\n"

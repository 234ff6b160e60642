"""The speed benchmark (``aerosim bench``): every hot path measured side by side, in one run, as ratios.

The machine is shared and noisy, so each speed is given against a baseline measured in the same run
(interleaved rounds, best of several): the FTB1 aircraft's JSBSim steps/s against JSBSim's own
shipped x24b and ball; a replay against a bare JSBSim loop of the same steps; the step-1 UKF
against a plain filterpy loop of the same filter; a Monte Carlo on two workers against one. Also
timed: model evaluation (batch and single state), the preflight fit, one diagnosis of the DTFT1
window and one of a 60-s, 50-Hz record, the withheld-effect benchmark (and four of its scenarios on
a Dask cluster against the local pool), and the peak memory of the Monte Carlo run. The world is used only to make flights to time things on; what is
timed is given the measured data and the parameter set identified from them.
"""

from __future__ import annotations

import os
import resource
import tempfile
import time
from pathlib import Path
from typing import Callable

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
FTB1 = ROOT / "aircraft" / "ftb1"


def _best(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def _jsbsim_baseline(name: str, dt: float, output_dir: Path):
    """One of JSBSim's own shipped aircraft at a flying condition (a speed baseline only); the
    output files its ``<output>`` opens (the ball's BallOut.csv) go to ``output_dir``."""
    import jsbsim

    from .jsbsim.loader import INTEGRATOR_PROPS, captured_output

    with captured_output():
        fdm = jsbsim.FGFDMExec(None)
        fdm.set_debug_level(0)
        fdm.set_dt(dt)
        fdm.set_output_path(str(output_dir))
        if not fdm.load_model(name):
            raise RuntimeError(f"JSBSim could not load its shipped aircraft {name!r}")
        fdm.disable_output()
    for prop in INTEGRATOR_PROPS:
        fdm[prop] = 5
    for prop, v in (("ic/h-sl-ft", 50000.0), ("ic/mach", 0.8), ("ic/alpha-rad", 0.08), ("ic/theta-rad", -0.2)):
        fdm[prop] = v
    fdm.run_ic()
    return fdm


def _quiet_run_ic(fdm) -> None:
    """run_ic of a shipped aircraft without its complaint about the output file it may not open."""
    from .jsbsim.loader import captured_output

    with captured_output():
        fdm.run_ic()


def jsbsim_steps(vehicle, params, steps: int = 2000, rounds: int = 7, dt: float = 0.005) -> dict:
    """Bare step loops of the three FTB1 aircraft files and of x24b and ball, rounds interleaved.

    Every round starts each aircraft again from its initial condition, so that all rounds time the
    same ``steps * dt`` of flight (run on, the dives would leave the atmosphere's table and the
    tables' usual Mach range: at 7 x 2000 steps of 5 ms FTB1 passed below sea level)."""
    from .aero import StructuredAeroModel
    from .jsbsim.build import write_aircraft
    from .jsbsim.simulator import Simulator

    model = StructuredAeroModel(params)
    ic = {"h_m": 15000.0, "mach": 0.8, "alpha_rad": 0.087, "theta_rad": -0.26}
    loops, resets, fdms, keep = {}, {}, {}, []
    with tempfile.TemporaryDirectory(prefix="aerosim-bench-") as tmp:
        for mode in ("analytic", "tabulated", "callback"):
            built = write_aircraft(vehicle, params, mode, Path(tmp) / mode)
            sim = Simulator(built.path, vehicle, model=model, dt=dt, check_load=False)
            sim.set_initial_conditions(ic)
            keep.append(sim)
            loops[f"FTB1 {mode}"] = sim._callback.step if mode == "callback" else sim.fdm.run
            resets[f"FTB1 {mode}"] = lambda sim=sim: sim.set_initial_conditions(ic)
            fdms[f"FTB1 {mode}"] = sim.fdm
        for name in ("x24b", "ball"):
            fdm = _jsbsim_baseline(name, dt, Path(tmp))
            keep.append(fdm)
            loops[name] = fdm.run
            resets[name] = lambda fdm=fdm: _quiet_run_ic(fdm)
            fdms[name] = fdm
        best = {k: np.inf for k in loops}
        for _ in range(rounds):
            for k, step in loops.items():
                resets[k]()
                t = time.perf_counter()
                for _ in range(steps):
                    step()
                best[k] = min(best[k], time.perf_counter() - t)
        flown = {}  # what one round flies, sampled after the timing
        for k, step in loops.items():
            resets[k]()
            mach = []
            for i in range(steps):
                step()
                if i % 50 == 0:
                    mach.append(fdms[k]["velocities/mach"])
            flown[k] = (float(min(mach)), float(max(mach)))
    rate = {k: steps / v for k, v in best.items()}
    return {"steps_per_s": rate, "ratio_to_x24b": {k: r / rate["x24b"] for k, r in rate.items()},
            "mach_flown": flown, "seconds_flown": steps * dt,
            "targets_ratio_to_x24b": {"FTB1 tabulated": 0.8, "FTB1 analytic": 0.5, "FTB1 callback": 0.1}}


def model_evaluation(params, n: int = 100_000) -> dict:
    from .aero import STATE_FIELDS, AeroState, StructuredAeroModel

    model = StructuredAeroModel(params)
    rng = np.random.default_rng(0)
    s = AeroState(**{f: rng.uniform(0.0, 0.2, n) for f in STATE_FIELDS})
    s.mach[:] = rng.uniform(0.3, 1.5, n)
    batch = _best(lambda: model.coefficients(s), 5)
    args = s.row(0)
    k = 5000
    one = _best(lambda: [model.coefficients_one(**args) for _ in range(k)], 3) / k
    return {"batch_states_per_s": n / batch, "single_state_us": one * 1e6,
            "targets": {"batch_states_per_s": 200_000, "single_state_us": 50}}


def replay_speed(flight, vehicle, params, rounds: int = 7) -> dict:
    """A 27-s DTFT1 replay at 120 Hz (tabulated) against a bare JSBSim loop of the same steps from
    the same initial state (``params``: a set that replays the whole window, e.g. the one
    identified on the flight).

    Three runs of one aircraft, measured in turn ``rounds`` times (the best of each kept, so that
    the host's load falls on all three alike): the ``replay`` command's run (every channel at the
    flight's 100-Hz times: the initial state, the steps, the record, the sensor view); the
    diagnosis's unit (the same run recording only what its 20-Hz residuals interpolate); and the
    bare loop (the initial condition set, then ``fdm.run()`` alone). ``replay_s`` is also the
    command's own timing of its run, without building the aircraft (``build_s``)."""
    from .jsbsim.build import write_aircraft
    from .jsbsim.simulator import Simulator
    from .replay import _EXTRA, REPLAY_RECORD, check_flight, initial_state, replay, run_windows

    command = [replay(flight, vehicle, params, 17.0, 44.0, mode="tabulated") for _ in range(3)]
    with tempfile.TemporaryDirectory(prefix="aerosim-bench-") as tmp:
        built = write_aircraft(vehicle, params, "tabulated", tmp)
        sim = Simulator(built.path, vehicle, dt=1 / 120, check_load=False, extra_channels=_EXTRA,
                        max_rate_rad_s=5.0, record=REPLAY_RECORD)
        part = check_flight(flight, vehicle, 17.0, 44.0)
        surfaces = part[["time_s"] + [s.channel for s in vehicle.surfaces]].assign(time_s=part["time_s"] - 17.0)
        ic = initial_state(part, 17.0, vehicle, None)
        t20 = np.arange(0.0, 27.0 + 1e-9, 0.05)
        steps = command[0].steps

        def bare():
            sim.set_initial_conditions(ic)
            for _ in range(steps):
                sim.fdm.run()

        runs = {"replay": lambda: run_windows(sim, part, vehicle, [(17.0, 44.0)]),
                "diagnosis": lambda: sim.run(ic, 27.0, surfaces, record_times=t20), "bare": bare}
        best = {k: float("inf") for k in runs}
        for _ in range(rounds):
            for k, fn in runs.items():
                best[k] = min(best[k], _best(fn, 1))
    return {"replay_s": min(r.seconds for r in command), "replay_run_s": best["replay"], "steps": steps,
            "bare_jsbsim_s": best["bare"], "replay_over_bare": best["replay"] / best["bare"],
            "diagnosis_run_s": best["diagnosis"], "diagnosis_run_over_bare": best["diagnosis"] / best["bare"],
            "build_s": min(r.build_seconds for r in command), "target_replay_s": 0.1}


def ukf_speed(flight, vehicle, n_plain: int = 200) -> dict:
    """The step-1 UKF (batched sigma points) against filterpy's own per-sigma-point loop."""
    from filterpy.kalman import MerweScaledSigmaPoints, UnscentedKalmanFilter

    from .ident.reconstruction import FlightPathReconstruction

    fpr = FlightPathReconstruction(vehicle)
    rec = min((fpr.run(flight, 17.0, 44.0) for _ in range(2)), key=lambda r: r.seconds)
    f = flight.frame[(flight.frame["time_s"] >= 17.0) & (flight.frame["time_s"] <= 44.0)]
    n_state = fpr.n
    pts = MerweScaledSigmaPoints(n_state, alpha=1e-3, beta=2.0, kappa=0.0)
    ukf = UnscentedKalmanFilter(n_state, 9, 0.01, hx=lambda x: fpr.h_imu(x[None])[0],
                                fx=lambda x, dt: fpr.fx(x[None], dt)[0], points=pts)
    ukf.x, ukf.P = fpr._initial(f)
    ukf.Q = fpr._Q(0.01)
    ukf.R = np.diag(fpr._noise()["imu"] ** 2)
    Z = f[["p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad",
           "psi_rad"]].to_numpy()
    t = time.perf_counter()
    for k in range(n_plain):
        ukf.predict()
        ukf.update(Z[k])
    plain_per_step = (time.perf_counter() - t) / n_plain
    ours_per_step = rec.forward_seconds / len(f)
    # and as the two-step method runs it, with the linearisation its step 2 smooths the regressors with
    linear = min((fpr.run(flight, 17.0, 44.0, linearise=True) for _ in range(2)), key=lambda r: r.seconds)
    return {"step1_seconds": rec.seconds, "forward_seconds": rec.forward_seconds, "samples": len(f),
            "us_per_step": ours_per_step * 1e6, "plain_filterpy_us_per_step": plain_per_step * 1e6,
            "speedup_over_plain_filterpy": plain_per_step / ours_per_step,
            "step1_linearised_seconds": linear.seconds, "target_s": 10}


def preflight_fit(prior, starts: int = 3, every: int = 1) -> dict:
    from .adb import AeroDatabase
    from .ident.preflight import fit_preflight
    from .study.pipeline import coarsen

    db = coarsen(AeroDatabase.load(FTB1 / "adb"), every)
    t = time.perf_counter()
    _, report = fit_preflight(db, prior, starts=starts)   # the default: the converged MAP fit
    seconds = time.perf_counter() - t
    t = time.perf_counter()
    _, plain = fit_preflight(db, prior, starts=starts, regularise=False)   # --plain, side by side
    plain_seconds = time.perf_counter() - t
    return {"seconds": seconds, "rows": len(db), "starts": starts,
            "stages": {s.name: round(s.seconds, 2) for s in report.stages},
            "converged": all(s.converged for s in report.stages),
            "max_error_pct": max(report.max_error_pct.values()),
            "plain_seconds": plain_seconds, "plain_converged": all(s.converged for s in plain.stages),
            "map_over_plain": seconds / plain_seconds, "target_s": 120}


def diagnosis(vehicle, params, effect_flight) -> dict:
    """One diagnosis of the DTFT1 window, the whole library, with its candidates on one process
    and on two (the answers are the same), and the profile of the two-process run by stage."""
    from .gap import diagnose

    out = {}
    for w in (1, 2):
        d = diagnose(effect_flight, vehicle, params, start=17.0, end=45.0, workers=w)
        out[f"workers_{w}"] = {"seconds": d.seconds, "answer": d.top, "replay_windows": d.replays,
                               "steps": sum(p["steps"] for p in d.profile),
                               "ranking": [(s.name, s.score) for s in d.ranking]}
    out["same_answers"] = out["workers_1"]["ranking"] == out["workers_2"]["ranking"]
    out["speedup_2_over_1"] = out["workers_1"]["seconds"] / out["workers_2"]["seconds"]
    out["seconds"], out["answer"], out["replay_windows"] = d.seconds, d.top, d.replays
    out["profile"] = d.profile
    out["target_s"] = 40
    return out


def record_diagnosis(rate_hz: float = 50.0) -> dict:
    """A full-library diagnosis of a 60-s record at ``rate_hz`` on 2 workers: the c172's multistep
    manoeuvre (elevator 3-2-1-1, aileron and rudder doublets, a thrust step) as a 50-Hz data system
    would record it, against the c172's preflight set (every axis's derivatives refitted first)."""
    from .flightdata import FlightData
    from .gap import diagnose
    from .params import ParameterSet
    from .vehicle import Vehicle
    from .world import fly

    c172 = FTB1.parent / "c172"
    vehicle = Vehicle.load(c172)
    prior = ParameterSet.load(c172 / "params" / "preflight.json")
    full = fly("multistep", seed=3, aircraft_dir=c172).measured
    step = max(int(round(1.0 / (rate_hz * float(np.median(np.diff(full.frame["time_s"])))))), 1)
    flight = FlightData(full.frame.iloc[::step].reset_index(drop=True), dict(full.meta))
    d = diagnose(flight, vehicle, prior, workers=2)
    return {"seconds": d.seconds, "record_s": float(np.ptp(flight.frame["time_s"])), "rate_hz": rate_hz,
            "answer": d.top, "replay_windows": d.replays, "target_s": 120}


def gap_benchmark(out: Path, scenarios=None) -> dict:
    """``aerosim diagnose --bench`` (``scenarios``: a subset) on the local pool, and four of its
    scenarios on the local pool and on a 2-worker Dask ``LocalCluster`` back to back (when
    ``distributed`` is installed): the times and whether the answers are the same."""
    from .gap.bench import run_benchmark

    t = time.perf_counter()
    whole = run_benchmark(out / "gap-suite", seed=0, scenarios=scenarios)
    res = {"suite_seconds": time.perf_counter() - t, "scenarios": whole["scenarios"],
           "top1_accuracy": whole["top1_accuracy"], "null_false_alarm": whole["null_false_alarm"],
           "target_s": 240}
    four = ["cg_offset", "unsteady", "null", "wake_lag"]
    try:
        import distributed
    except ImportError:
        return res
    t = time.perf_counter()
    local = run_benchmark(out / "gap-local", seed=0, scenarios=four)
    res["four_local_s"] = time.perf_counter() - t
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        t = time.perf_counter()
        dask = run_benchmark(out / "gap-dask", seed=0, scenarios=four, scheduler=client)
        res["four_dask_s"] = time.perf_counter() - t
    res["dask_over_local"] = res["four_dask_s"] / res["four_local_s"]
    keys = ("top", "answer_set", "top_score", "top_parameters")
    res["dask_same_answers"] = all(all(a[k] == b[k] for k in keys) for a, b in zip(local["rows"], dask["rows"]))
    return res


def montecarlo(flight, vehicle, params, reconstruction, n: int, out: Path) -> dict:
    """The dispersion on one worker and on two: the scaling, and the peak memory of each."""
    from .montecarlo import run_montecarlo

    out_ = {}
    for w in (1, 2):
        before = _children_rss_mb()
        r = run_montecarlo(flight, vehicle, params, n, out / f"mc_{w}", 17.0, 44.0, window=5.0,
                           reconstruction=reconstruction, seed=0, workers=w)
        out_[f"workers_{w}"] = {"seconds": r.seconds, "replays_per_s": r.n / r.seconds,
                                "peak_worker_rss_mb": max(_children_rss_mb(), before),
                                "mean_coverage_95": r.summary()["mean_coverage_95"]}
    out_["n"] = n
    out_["speedup_2_over_1"] = out_["workers_1"]["seconds"] / out_["workers_2"]["seconds"]
    out_["seconds_per_1000_on_2"] = out_["workers_2"]["seconds"] * 1000 / n
    out_["parent_peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    out_["targets"] = {"seconds_per_1000_on_2": 60, "speedup_2_over_1": 1.7, "peak_memory_mb": 2048}
    return out_


def output_error(workers=(1, 2)) -> dict:
    """Output error on the c172's 60-s multistep manoeuvre (27 gains, 8 initial states), on one and
    on two processes; and the compatibility check of the same flight."""
    from .ident.compatibility import check_compatibility
    from .ident.output_error import Manoeuvre, identify_output_error
    from .params import ParameterSet
    from .vehicle import Vehicle
    from .world import fly

    c172 = FTB1.parent / "c172"
    vehicle = Vehicle.load(c172)
    prior = ParameterSet.load(c172 / "params" / "preflight.json")
    flight = fly("multistep", seed=3, aircraft_dir=c172).measured
    out: dict = {"manoeuvre_s": 60.0, "target_s_on_2": 30.0}
    for w in workers:
        r = identify_output_error([Manoeuvre(flight, 0.0, 60.0)], vehicle, prior, workers=w)
        out[f"workers_{w}"] = {"seconds": r.seconds, "replays": r.replays, "parameters": len(r.names),
                               "identified": len(r.identified)}
    if 1 in workers and 2 in workers:
        out["speedup_2_over_1"] = out["workers_1"]["seconds"] / out["workers_2"]["seconds"]
    t = time.perf_counter()
    check_compatibility(flight, vehicle)
    out["compatibility_check_s"] = time.perf_counter() - t
    return out


def _share(z) -> float:
    z = np.abs(np.asarray(z, float))
    return float(np.mean(z < 2.0)) if z.size else float("nan")


def output_error_coverage(seeds: int, first: int = 100) -> dict:
    """Output error on the c172 elevator 3-2-1-1 (1-13 s, longitudinal) of ``seeds`` synthetic
    multisteps: how often the corrected and the conventional Cramér-Rao bounds cover the truth at
    2 sigma over the identified parameters. The truth is read from the world only here, to score
    what the estimator was given without it."""
    from .ident.output_error import Manoeuvre, identify_output_error
    from .params import ParameterSet
    from .vehicle import Vehicle
    from .world import fly

    t = time.perf_counter()
    c172 = FTB1.parent / "c172"
    vehicle, prior = Vehicle.load(c172), ParameterSet.load(c172 / "params" / "preflight.json")
    corr, conv = [], []
    for seed in range(first, first + seeds):
        f = fly("multistep", seed=seed, aircraft_dir=c172)
        truth = ParameterSet.from_dict(f.truth["parameters"])
        r = identify_output_error([Manoeuvre(f.measured, 1.0, 13.0, "3211")], vehicle, prior, axes="longitudinal")
        for n, e, sk, sc in zip(r.names, r.estimate, r.std_corrected, r.std_conventional):
            if n in r.identified:
                corr.append((e - truth.value(n)) / sk)
                conv.append((e - truth.value(n)) / sc)
    return {"estimates": len(corr), "corrected": _share(corr), "conventional": _share(conv),
            "seconds": time.perf_counter() - t}


def two_step_coverage(seeds: int, first: int = 100) -> dict:
    """The FTB1 two-step method on ``seeds`` synthetic DTFT1 flights: the share of the selected
    parameters whose corrected (and conventional) bound covers the truth at 2 sigma."""
    from .ident.postflight import identify_flight
    from .params import ParameterSet
    from .vehicle import Vehicle
    from .world import fly, truth_parameters

    t = time.perf_counter()
    vehicle, preflight = Vehicle.load(FTB1), ParameterSet.load(FTB1 / "params" / "preflight.json")
    truth = truth_parameters(preflight)
    corr, conv = [], []
    for seed in range(first, first + seeds):
        tab = identify_flight(fly("dtft1", seed=seed).measured, vehicle, preflight).table(truth)
        corr += list((tab["estimate"] - tab["truth"]) / tab["std_corrected"])
        conv += list((tab["estimate"] - tab["truth"]) / tab["std_conventional"])
    return {"estimates": len(corr), "corrected": _share(corr), "conventional": _share(conv),
            "seconds": time.perf_counter() - t}


def coverage(seeds: int) -> dict:
    """Both coverages over ``seeds`` flights each (:func:`output_error_coverage`, :func:`two_step_coverage`)."""
    return {"seeds": seeds, "target_2sigma": [0.80, 0.99],
            "c172_3211_output_error": output_error_coverage(seeds), "ftb1_dtft1_two_step": two_step_coverage(seeds)}


def _children_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


def run_bench(out: Path, quick: bool = False, progress: Callable[[str], None] | None = None,
              coverage_seeds: int | None = None) -> dict:
    """Every measurement; ``quick`` shrinks the slow ones (coarse preflight fit, 100 Monte Carlo
    draws, 3 coverage seeds against 20); ``coverage_seeds`` = 0 leaves the coverage out."""
    from .ident.postflight import identify_flight
    from .params import ParameterSet
    from .vehicle import Vehicle
    from .world import fly

    say = progress or (lambda m: None)
    t0 = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    vehicle = Vehicle.load(FTB1)
    preflight = ParameterSet.load(FTB1 / "params" / "preflight.json")
    prior = ParameterSet.load(FTB1 / "params" / "prior.json")
    flight = fly("dtft1", seed=1).measured
    results: dict = {"cpu_count": os.cpu_count(), "quick": quick}
    say("JSBSim steps/s: FTB1 analytic, tabulated, callback; x24b, ball")
    results["jsbsim"] = jsbsim_steps(vehicle, preflight)
    say("model evaluation")
    results["model"] = model_evaluation(preflight)
    say("identification (for the replay, the diagnosis and the Monte Carlo)")
    ident = identify_flight(flight, vehicle, preflight)
    say("replay")
    results["replay"] = replay_speed(flight, vehicle, ident.params)
    say("step-1 UKF")
    results["ukf"] = ukf_speed(flight, vehicle)
    say("preflight fit")
    results["preflight_fit"] = preflight_fit(prior, starts=1 if quick else 3, every=3 if quick else 1)
    say("one diagnosis")
    results["diagnosis"] = diagnosis(vehicle, ident.params, fly("dtft1", ["unsteady", "turbulence=1"], seed=3).measured)
    say("a diagnosis of a 60-s, 50-Hz record (c172)")
    results["record_diagnosis"] = record_diagnosis()
    say("the withheld-effect benchmark" + (" (four scenarios)" if quick else "") + "; four scenarios on Dask")
    results["gap_benchmark"] = gap_benchmark(out, ["cg_offset", "unsteady", "null", "wake_lag"] if quick else None)
    n = 100 if quick else 1000
    say(f"Monte Carlo: {n} replays on 1 and on 2 workers")
    with tempfile.TemporaryDirectory(prefix="aerosim-bench-mc-", dir=out) as tmp:
        results["montecarlo"] = montecarlo(flight, vehicle, ident.params, ident.reconstruction.frame, n, Path(tmp))
    say("output error on the c172 manoeuvre" + ("" if quick else ", on 1 and on 2 processes"))
    results["output_error"] = output_error(workers=(2,) if quick else (1, 2))
    seeds = (3 if quick else 20) if coverage_seeds is None else coverage_seeds
    if seeds > 0:
        say(f"Cramér-Rao coverage: {seeds} seeds of the c172 3-2-1-1 (output error) and of DTFT1 (two-step)")
        results["coverage"] = coverage(seeds)
    results["wall_seconds"] = time.perf_counter() - t0
    return results


def table(r: dict) -> str:
    """The benchmark as Markdown."""
    j = r["jsbsim"]
    lines = [f"| JSBSim aircraft | steps/s | x24b = 1 | target | Mach over the {j['seconds_flown']:g} s timed |",
             "|---|---:|---:|---:|---|"]
    for k, v in j["steps_per_s"].items():
        tgt = j["targets_ratio_to_x24b"].get(k)
        lo, hi = j["mach_flown"][k]
        lines.append(f"| {k} | {v:,.0f} | {j['ratio_to_x24b'][k]:.2f} | {f'≥ {tgt}' if tgt else ''} "
                     f"| {lo:.2f}-{hi:.2f} |")
    m, rp, u, pf, d, mc = r["model"], r["replay"], r["ukf"], r["preflight_fit"], r["diagnosis"], r["montecarlo"]
    lines += ["", "| measurement | value | against | target |", "|---|---:|---|---:|",
              f"| model, batch | {m['batch_states_per_s']:,.0f} states/s | | ≥ 200,000 |",
              f"| model, single state | {m['single_state_us']:.1f} µs | | ≤ 50 µs |",
              f"| 27-s DTFT1 replay at 120 Hz (tabulated), the `replay` command's run | {rp['replay_s']:.3f} s "
              f"(building the aircraft {rp['build_s']:.1f} s) | | ≤ 0.1 s |",
              f"| the same run, all channels at the flight's 100-Hz times | {rp['replay_run_s']:.3f} s | bare JSBSim "
              f"loop of its steps from its initial state {rp['bare_jsbsim_s']:.3f} s (×{rp['replay_over_bare']:.2f}) "
              f"| ≤ 1.5× |",
              f"| the same run as the diagnosis runs it (20-Hz residuals) | {rp['diagnosis_run_s']:.3f} s | the bare "
              f"loop (×{rp['diagnosis_run_over_bare']:.2f}) | ≤ 1.5× |",
              f"| step-1 UKF per step | {u['us_per_step']:.0f} µs | plain filterpy loop "
              f"{u['plain_filterpy_us_per_step']:.0f} µs (×{u['speedup_over_plain_filterpy']:.1f} faster) | |",
              f"| step 1 over 27 s at 100 Hz (filter + smoother; linearised for step 2) | "
              f"{u['step1_seconds']:.2f} s; {u['step1_linearised_seconds']:.2f} s | | < 10 s |",
              f"| preflight fit, MAP ({pf['rows']} rows, {pf['starts']} starts; converged: {pf['converged']}, "
              f"max error {pf['max_error_pct']:.2f} % of range) | {pf['seconds']:.1f} s | plain fit (`--plain`, "
              f"converged: {pf['plain_converged']}) {pf['plain_seconds']:.1f} s (×{pf['map_over_plain']:.2f}) "
              f"| ≤ {pf['target_s']} s |",
              f"| one diagnosis, whole library, 2 workers | {d['seconds']:.1f} s (answer {d['answer']}) | "
              f"{d['speedup_2_over_1']:.2f}x over 1 worker (same answers: {d['same_answers']}) | < 40 s |",
              f"| Monte Carlo, {mc['n']} replays, 1 worker | {mc['workers_1']['seconds']:.1f} s | | |",
              f"| Monte Carlo, {mc['n']} replays, 2 workers | {mc['workers_2']['seconds']:.1f} s | "
              f"×{mc['speedup_2_over_1']:.2f} over 1 worker | ≥ 1.7× |",
              f"| 1,000 replays on 2 workers | {mc['seconds_per_1000_on_2']:.1f} s | | ≤ 60 s |",
              f"| Monte Carlo peak memory | worker {mc['workers_2']['peak_worker_rss_mb']:.0f} MB, parent "
              f"{mc['parent_peak_rss_mb']:.0f} MB | | < 2 GB |",
              ]
    if (rd := r.get("record_diagnosis")) is not None:
        lines.append(f"| diagnosis of a {rd['record_s']:.0f}-s, {rd['rate_hz']:g}-Hz record (c172), whole library, 2 workers | "
                     f"{rd['seconds']:.1f} s (answer {rd['answer']}) | | ≤ {rd['target_s']} s |")
    if (gb := r.get("gap_benchmark")) is not None:
        lines.append(f"| `aerosim diagnose --bench`, {gb['scenarios']} scenarios, local pool | {gb['suite_seconds']:.0f} s "
                     f"(top-1 {100 * gb['top1_accuracy']:.0f} %) | | ≤ {gb['target_s']} s for 14 |")
        if "four_dask_s" in gb:
            lines.append(f"| four of its scenarios on a 2-worker Dask LocalCluster | {gb['four_dask_s']:.1f} s | local pool "
                         f"{gb['four_local_s']:.1f} s (×{gb['dask_over_local']:.2f}; same answers: "
                         f"{gb['dask_same_answers']}) | ≤ 1.10× |")
    if (oe := r.get("output_error")) is not None:
        two = oe["workers_2"]
        one = oe.get("workers_1")
        lines += [f"| output error, c172 60-s manoeuvre ({two['parameters']} gains), 2 processes | {two['seconds']:.1f} s "
                  f"({two['replays']} replays) | " + (f"1 process {one['seconds']:.1f} s (×{oe['speedup_2_over_1']:.2f})"
                                                      if one else "") + " | < 30 s |",
                  f"| compatibility check, same flight | {oe['compatibility_check_s']:.1f} s | | |"]
    if (cv := r.get("coverage")) is not None:
        lines += ["", f"Cramér-Rao bounds covering the truth at 2σ, {cv['seeds']} seeds each (target 80-99 %, corrected):",
                  "", "| estimator, manoeuvre | estimates | corrected | conventional | seconds |", "|---|---:|---:|---:|---:|"]
        for key, label in (("c172_3211_output_error", "output error, c172 elevator 3-2-1-1 (longitudinal)"),
                           ("ftb1_dtft1_two_step", "two-step, FTB1 DTFT1")):
            c = cv[key]
            lines.append(f"| {label} | {c['estimates']} | {100 * c['corrected']:.1f} % | "
                         f"{100 * c['conventional']:.1f} % | {c['seconds']:.0f} |")
    if d.get("profile"):
        lines += ["", "Where one diagnosis spends its time (2 workers):", "",
                  "| stage | seconds | replay windows | JSBSim steps |", "|---|---:|---:|---:|"]
        lines += [f"| {p['stage']} | {p['seconds']:.1f} | {p['replays']} | {p['steps']:,} |" for p in d["profile"]]
    lines += ["", f"wall time {r['wall_seconds']:.0f} s on {r['cpu_count']} cores"]
    return "\n".join(lines) + "\n"

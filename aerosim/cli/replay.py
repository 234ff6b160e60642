"""Validation commands: ``aerosim replay`` (open-loop replay, Fig. 15), ``aerosim diagnose`` (the
sim-to-real gap) and ``aerosim montecarlo`` (dispersion bands)."""

from __future__ import annotations

from pathlib import Path

from .common import (AerosimError, add_aircraft, add_out, aircraft_dir, count, finite, flight_segment,
                     positive, read_flight, resolve)


def cmd_replay(args) -> dict:
    """Open-loop replay driven by the measured surfaces, compared with the flight (Fig. 15)."""
    import pandas as pd

    from ..fileio import atomic_write_text
    from ..params import ParameterSet
    from ..replay import compare, plot_replays, plot_residuals, replay
    from ..report import save_figure
    from ..vehicle import Vehicle

    aircraft, _ = resolve(args)
    vehicle = Vehicle.load(aircraft)
    path, flight, start, end, recon = flight_segment(args, "replay", vehicle)
    param_files = args.params or [aircraft / "params" / "preflight.json"]
    labels = []
    for p in param_files:
        label = Path(p).parent.name if Path(p).stem == "params" else Path(p).stem
        while label in labels:
            label += "'"
        labels.append(label)
    runs, flights, applied = [], [], {}
    for p, lab in zip(param_files, labels):
        corr = _corrections(args, p)
        seen = flight if corr is None else corr.unbiased(flight, start)
        runs.append(replay(seen, vehicle, ParameterSet.load(p), start, end, window=args.window, label=lab,
                           mode=args.mode, reconstruction=recon,
                           initial_correction=None if corr is None else corr.initial_correction))
        flights.append(seen)
        if corr is not None:
            windows = [a for a, _ in runs[-1].windows]
            m = corr.manoeuvre_at(start)
            applied[lab] = {"file": corr.source, "output_biases": m.output_biases if m else {},
                            "initial_state_windows": corr.windows_matched(windows), "windows": len(windows)}
    overall = pd.concat([compare(f, [r]) for f, r in zip(flights, runs)], ignore_index=True)
    per_window = (pd.concat([compare(f, [r], per_window=True) for f, r in zip(flights, runs)], ignore_index=True)
                  if args.window else pd.DataFrame())
    if len({id(f) for f in flights}) == 1:   # the figures show the flight as every run saw it
        flight = flights[0]
    out = args.out
    atomic_write_text(out / "metrics.csv", pd.concat([overall, per_window], ignore_index=True)
                      .to_csv(index=False, float_format="%.6g"))
    what = f"{start:g}-{end:g} s" + (f", restarted every {args.window:g} s" if args.window else ", one open-loop run")
    save_figure(plot_replays(flight, runs, f"Open-loop replay of {path.name} ({what})"), out / "replay.png")
    save_figure(plot_residuals(flight, runs), out / "residuals.png")
    table = {r.label: {row.channel: {"tic": row.tic, "rms": row.rms} for row in overall[overall.params == r.label].itertuples()}
             for r in runs}
    return {"command": "replay", "flight": str(path), "start_s": start, "end_s": end, "window_s": args.window,
            "mode": args.mode, "params": [str(p) for p in param_files], "metrics": table,
            "diverged": {r.label: r.diverged for r in runs},
            "replay_seconds": {r.label: round(r.seconds, 4) for r in runs},
            "steps": {r.label: r.steps for r in runs}, "corrections": applied,
            "outputs": ["replay.png", "residuals.png", "metrics.csv", "summary.json"]}


def _corrections(args, params_path):
    """The output-error corrections to apply with ``params_path``: ``--corrections FILE``, else
    the corrections.json its fit wrote beside it; none with ``--no-corrections``."""
    from ..corrections import Corrections

    if getattr(args, "no_corrections", False):
        return None
    if getattr(args, "corrections", None) is not None:
        return Corrections.load(args.corrections)
    return Corrections.beside(params_path) if params_path is not None else None


def _diagnose_campaign(args, flights: list[Path], read, vehicle, params, params_path) -> dict:
    """``diagnose FLIGHT... --campaign``: each flight diagnosed, one ranking across them."""
    from ..fileio import atomic_write_text
    from ..gap.campaign import diagnose_campaign
    from ..gap.report import markdown

    corr = _corrections(args, params_path)
    named = []
    for path in flights:
        f = read(Path(path))
        if corr is not None:
            f = corr.unbiased(f, args.start if args.start is not None else float(f.time_s[0]))
        named.append((Path(path).stem if Path(path).is_file() else Path(path).name, f))
    if len({n for n, _ in named}) < len(named):
        named = [(f"{i + 1}-{n}", f) for i, (n, f) in enumerate(named)]
    camp = diagnose_campaign(named, vehicle, params, start=args.start, end=args.end, candidates=args.candidate,
                             max_effects=args.max_effects, workers=args.workers, scheduler=args.scheduler,
                             design_next=not args.no_design, progress=lambda m: print(f"  {m}", flush=True))
    out = args.out
    for (name, _), d in zip(named, camp.diagnoses):
        atomic_write_text(out / name / "report.md", markdown(d, name))
    atomic_write_text(out / "campaign.md", camp.markdown())
    atomic_write_text(out / "campaign.csv", camp.table.to_csv(index=False))
    return {"command": "diagnose --campaign", "params": str(params_path), **camp.summary(),
            "outputs": ["campaign.md", "campaign.csv", "summary.json"] + [f"{n}/report.md" for n, _ in named]}


def cmd_diagnose(args) -> dict:
    """Diagnose the sim-to-real gap: where it lies, which unmodelled effect causes it, how far it
    shrinks once added (held-out data). With --bench: the withheld-effect benchmark suite."""
    import json

    from ..fileio import atomic_write_text
    from ..report import save_figure

    out = args.out
    if args.bench:
        if args.flight:
            raise AerosimError(f"diagnose --bench flies its own flights: it takes no FLIGHT (got "
                               f"{', '.join(map(str, args.flight))})")
        from ..gap.bench import (ALL_SCENARIOS, DTFT2_EFFECTS, HARDSHIP, MISSPECIFIED, NULLS, OUT_OF_LIBRARY,
                                 SCENARIOS, TWO_EFFECT, run_benchmark, table)

        unknown = [n for n in (args.scenario or []) if n not in ALL_SCENARIOS]
        if unknown:
            raise AerosimError(f"unknown benchmark scenario(s) {', '.join(unknown)}; scenarios are "
                               f"{', '.join(ALL_SCENARIOS)}")
        chosen = args.scenario or list(SCENARIOS)
        if args.extended:
            extended = (*OUT_OF_LIBRARY, *MISSPECIFIED, *NULLS, *TWO_EFFECT, *HARDSHIP, *DTFT2_EFFECTS)
            chosen = chosen + [n for n in extended if n not in chosen]
        summary = run_benchmark(out, seed=args.seed, scenarios=chosen, progress=print,
                                workers=args.workers, scheduler=args.scheduler)
        atomic_write_text(out / "benchmark.md", "# Gap-diagnosis benchmark\n\n" + table(summary))
        summary = json.loads(json.dumps(summary, default=float))
        return {"command": "diagnose --bench", **summary, "outputs": ["benchmark.md", "summary.json"]}
    flights = list(args.flight or [])
    if not flights:
        raise AerosimError("diagnose: give a FLIGHT (folder or CSV), or --bench")
    if len(flights) > 1 and not args.campaign:
        raise AerosimError(f"diagnose: {len(flights)} flights given; several flights are a --campaign "
                           "(or use --holdout FLIGHT to score one flight's candidates on another)")
    if args.campaign and (args.holdout is not None or args.split is not None):
        raise AerosimError("diagnose --campaign: each flight is scored on its own folds; --holdout and --split "
                           "do not apply")
    from ..flightdata import FlightData
    from ..gap import diagnose
    from ..gap.report import (markdown, plot_before_after, plot_hysteresis, plot_ranking, plot_residual_map,
                              plot_spectra)
    from ..params import ParameterSet
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)

    def read(path: Path) -> FlightData:
        return read_flight(path, "output-error", vehicle)

    if args.campaign:
        return _diagnose_campaign(args, flights, read, vehicle, ParameterSet.load(params_path), params_path)
    args.flight = flights[0]

    flight = read(Path(args.flight))
    holdout = read(Path(args.holdout)) if args.holdout is not None else None
    params = ParameterSet.load(params_path)
    corr = _corrections(args, params_path)
    if corr is not None:   # the sensor biases the fit found; its initial states belong to its own windows
        flight = corr.unbiased(flight, args.start if args.start is not None else float(flight.time_s[0]))
        if holdout is not None:
            holdout = corr.unbiased(holdout, float(holdout.time_s[0]))
    diag = diagnose(flight, vehicle, params, holdout=holdout, split_s=args.split, start=args.start, end=args.end,
                    candidates=args.candidate, max_effects=args.max_effects, workers=args.workers,
                    scheduler=args.scheduler, design_next=not args.no_design,
                    progress=lambda m: print(f"  {m}", flush=True))
    save_figure(plot_residual_map(diag), out / "residual_map.png")
    save_figure(plot_ranking(diag), out / "ranking.png")
    save_figure(plot_before_after(diag), out / "before_after.png")
    save_figure(plot_hysteresis(diag, vehicle), out / "hysteresis.png")
    save_figure(plot_spectra(diag, vehicle), out / "spectra.png")
    atomic_write_text(out / "report.md", markdown(diag, Path(args.flight).name))
    atomic_write_text(out / "regions.csv", __import__("pandas").DataFrame(diag.regions).to_csv(index=False))
    summary = json.loads(json.dumps(diag.summary(), default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    return {"command": "diagnose", "flight": str(args.flight), "params": str(params_path),
            "corrections": corr.source if corr is not None else None,
            "holdout": str(args.holdout) if args.holdout else None, **summary,
            "outputs": ["report.md", "residual_map.png", "hysteresis.png", "ranking.png", "before_after.png",
                        "spectra.png", "regions.csv",
                        "summary.json"]}


def cmd_montecarlo(args) -> dict:
    """Monte Carlo dispersion: replay the flight with N parameter sets drawn from the parameters'
    1 sigma; percentile bands of every channel and the share of the flight inside the 95 % band.
    A local process pool by default, a Dask cluster with --scheduler ADDRESS; same bands for the
    same seed either way."""
    from ..fileio import atomic_write_text
    from ..montecarlo import plot_bands, run_montecarlo
    from ..params import ParameterSet
    from ..report import save_figure
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    path, flight, start, end, recon = flight_segment(args, "replay", vehicle)
    corr = _corrections(args, params_path)
    if corr is not None:
        flight = corr.unbiased(flight, start)
    out = args.out
    res = run_montecarlo(flight, vehicle, params, args.n, out, start, end, window=args.window,
                         reconstruction=recon, seed=args.seed, scheduler=args.scheduler, workers=args.workers,
                         progress=True, initial_correction=None if corr is None else corr.initial_correction)
    atomic_write_text(out / "bands.csv", res.bands_frame().to_csv(index=False, float_format="%.7g"))
    save_figure(plot_bands(res), out / "bands.png")
    return {"command": "montecarlo", "flight": str(path), "params": str(params_path), "seed": args.seed,
            "start_s": start, "end_s": end, "window_s": args.window, **res.summary(),
            "corrections": corr.source if corr is not None else None,
            "outputs": ["bands.png", "bands.csv", "draws.npy", "summary.json"]}


def _add_corrections(p) -> None:
    group = p.add_mutually_exclusive_group()
    group.add_argument("--corrections", type=Path, default=None,
                       help="output biases and initial states an output-error fit estimated (its corrections.json; "
                            "default: the one beside the --params file, if that fit wrote one)")
    group.add_argument("--no-corrections", action="store_true", help="apply no corrections")


def register(sub) -> None:
    p = sub.add_parser("replay", help="open-loop replay driven by the measured surfaces", description=cmd_replay.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (flight.csv) or CSV file")
    p.add_argument("--aircraft", type=aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    p.add_argument("--params", type=Path, action="append", default=None,
                   help="parameter set to replay (repeatable; default <aircraft>/params/preflight.json)")
    p.add_argument("--window", type=positive, default=None, help="restart from the flight's state every SECONDS")
    p.add_argument("--start", type=finite, default=None, help="start time [s] (default: the flight's first)")
    p.add_argument("--end", type=finite, default=None, help="end time [s] (default: the flight's last)")
    p.add_argument("--reconstruction", type=Path, default=None,
                   help="step-1 reconstruction CSV (identify flight's reconstruction.csv) for the initial states")
    p.add_argument("--mode", choices=("analytic", "tabulated"), default="tabulated")
    _add_corrections(p)
    add_out(p)
    p.set_defaults(func=cmd_replay, command="replay")

    p = sub.add_parser("diagnose", help="sim-to-real gap: where, which unmodelled effect, how far it shrinks",
                       description=cmd_diagnose.__doc__)
    p.add_argument("flight", type=Path, nargs="*", default=None,
                   help="flight folder (flight.csv) or CSV file (several with --campaign)")
    p.add_argument("--aircraft", type=aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    p.add_argument("--params", type=Path, default=None,
                   help="parameter set of the model (default <aircraft>/params/preflight.json)")
    p.add_argument("--campaign", action="store_true",
                   help="diagnose every FLIGHT with the same model and rank the effects across them")
    held = p.add_mutually_exclusive_group()
    held.add_argument("--holdout", type=Path, default=None, help="a second flight to score the candidates on")
    held.add_argument("--split", type=finite, default=None, metavar="T",
                      help="fit before T seconds, score after (default: 2-fold CV over interleaved 1-s blocks)")
    p.add_argument("--start", type=finite, default=None, help="start [s] (default: where qbar >= 10 %% of its peak)")
    p.add_argument("--end", type=finite, default=None, help="end [s]")
    p.add_argument("--candidate", action="append", default=None, metavar="NAME",
                   help="restrict to these candidate effects (repeatable; default: the whole library)")
    _add_corrections(p)
    p.add_argument("--max-effects", type=count(0), default=2,
                   help="effects added one after the other at most (default 2)")
    p.add_argument("--no-design", action="store_true",
                   help="when the answer is ambiguous, do not design the input that would separate it "
                        "(what to fly next; about 10 s)")
    p.add_argument("--workers", type=count(1), default=None,
                   help="processes the candidates are fitted on (default: up to 2; the answers do not depend "
                        "on it)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="fit the candidates on this Dask cluster instead (tcp://host:8786; the same answers)")
    p.add_argument("--bench", action="store_true", help="run the withheld-effect benchmark instead")
    p.add_argument("--scenario", action="extend", nargs="+", default=None, metavar="NAME",
                   help="--bench: only these scenarios (--scenario A B, or repeated)")
    p.add_argument("--extended", action="store_true",
                   help="--bench: add the effects no candidate describes (right answer: unexplained), in-library "
                        "effects in other forms, further null flights (calm DTFT1, DTFT2, the stall manoeuvre) and "
                        "two-effect flights (up to two effects accepted)")
    p.add_argument("--seed", type=count(0), default=0, help="--bench: seed of the run (default 0)")
    add_out(p)
    p.set_defaults(func=cmd_diagnose, command="diagnose")

    p = sub.add_parser("montecarlo", help="dispersion: replays with parameters drawn from their 1 sigma, bands",
                       description=cmd_montecarlo.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (with flight.csv) or CSV")
    add_aircraft(p)
    p.add_argument("-n", type=count(1), default=200, help="number of draws (default 200)")
    p.add_argument("--start", type=finite, default=None)
    p.add_argument("--end", type=finite, default=None)
    p.add_argument("--window", type=positive, default=None, help="restart every WINDOW s from the flight's state")
    p.add_argument("--reconstruction", type=Path, default=None,
                   help="step-1 reconstruction CSV for the restarts' initial states")
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (default: a local process pool)")
    p.add_argument("--workers", type=count(1), default=None, help="local pool size (default: all cores)")
    _add_corrections(p)
    add_out(p)
    p.set_defaults(func=cmd_montecarlo, command="montecarlo")

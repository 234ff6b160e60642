"""The ``aerosim`` command: one thin subcommand per job, over the public API.

Library errors (:class:`aerosim.errors.AerosimError`) become a one-line message on stderr and exit
code 2, in one place (:func:`main`). Every subcommand writes its outputs and a ``summary.json`` with
its headline figures into its ``--out`` folder, each file written atomically.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .errors import AerosimError


def _aircraft_dir(value: str) -> Path:
    path = Path(value)
    if not (path / "vehicle.toml").is_file():
        raise argparse.ArgumentTypeError(f"{value}: not a vehicle folder (no vehicle.toml in it)")
    return path


def _default_aircraft() -> Path:
    return Path(__file__).resolve().parents[1] / "aircraft" / "ftb1"


def _add_aircraft(p: argparse.ArgumentParser, params: bool = True) -> None:
    p.add_argument("--aircraft", type=_aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    if params:
        p.add_argument("--params", type=Path, default=None,
                       help="parameter-set JSON (default: <aircraft>/params/preflight.json)")


def _resolve(args) -> tuple[Path, Path | None]:
    aircraft = args.aircraft or _default_aircraft()
    params = getattr(args, "params", None)
    if params is None and hasattr(args, "params"):
        params = aircraft / "params" / "preflight.json"
    return aircraft, params


def _flight_segment(args):
    """The flight of ``args.flight`` (folder or CSV), its ``--start``/``--end`` (default: all of it)
    and the ``--reconstruction`` frame (or None)."""
    from .flightdata import FlightData

    path = Path(args.flight)
    flight = FlightData.read(_flight_file(path))
    t = flight.time_s
    start = args.start if args.start is not None else float(t[0])
    end = args.end if args.end is not None else float(t[-1])
    recon = FlightData.read_csv(args.reconstruction).frame if args.reconstruction is not None else None
    return path, flight, start, end, recon


# --------------------------------------------------------------------------- import
def cmd_import(args) -> dict:
    """Import a flight log (CSV or Parquet) through a channel map (TOML): canonical channels in SI.

    The map names, for each canonical channel, the source column and its unit; time comes from a
    column or a fixed rate; ``[options] rate_hz`` resamples. Every problem is reported with the file,
    the column and the row range, and nothing is written unless the whole log passes.
    """
    import numpy as np

    from .dataimport import JOB_CHANNELS, ChannelMap, export, import_flight
    from .vehicle import Vehicle

    cmap = ChannelMap.load(args.map)
    need: tuple[str, ...] = ()
    for job in args.for_job or ():
        need += tuple(c for c in JOB_CHANNELS[job] if c not in need)
    if args.for_job and args.aircraft is not None:
        vehicle = Vehicle.load(args.aircraft)
        need += tuple(f"{s.name}_rad" for s in vehicle.surfaces)
        if vehicle.thrust is not None:
            need += ("thrust_n",)
    flight = import_flight(args.log, cmap, require=need)
    name = f"flight.{args.format}"
    export(flight, args.out / name)
    t = flight.time_s
    dt = np.diff(t)
    return {"command": "import", "log": str(args.log), "map": str(args.map), "rows": int(t.size),
            "start_s": float(t[0]), "end_s": float(t[-1]), "median_rate_hz": float(1.0 / np.median(dt)),
            "channels": [c for c in flight.frame.columns if c != "time_s"], "checked_for": list(args.for_job or ()),
            "outputs": [name, "summary.json"]}


# --------------------------------------------------------------------------- check
def cmd_check(args) -> dict:
    """Data compatibility check: IMU biases, air-data biases, scale factors and delay, and wind,
    from the flight's kinematic consistency; writes the corrected flight."""
    from .fileio import atomic_write_text
    from .flightdata import FlightData
    from .ident.compatibility import ERRORS, check_compatibility
    from .report import plot_compatibility, save_figure
    from .vehicle import Vehicle

    aircraft, _ = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    path = Path(args.flight)
    flight = FlightData.read(_flight_file(path))
    estimate = None
    if args.estimate:
        estimate = tuple(n.strip() for n in args.estimate.split(","))
    res = check_compatibility(flight, vehicle, args.start, args.end, estimate=estimate)
    out = args.out
    table = res.table
    atomic_write_text(out / "table.csv", table.to_csv(index=False, float_format="%.6g"))
    md = ["| parameter | unit | estimate | σ conventional | σ corrected |", "|---|---|---:|---:|---:|"]
    md += [f"| {r.parameter} | {r.unit} | {r.estimate:.5g} | {r.std_conventional:.2g} | {r.std_corrected:.2g} |"
           for r in table.itertuples()]
    atomic_write_text(out / "table.md", "\n".join(md) + "\n")
    corrected = res.corrected(flight)
    corrected.to_csv(out / "flight.csv")
    from .fileio import atomic_write_json

    atomic_write_json(out / "flight.json", {"format": "aerosim.flight", "version": 1, "source": str(path),
                                            "corrected_by": "aerosim check",
                                            "compatibility": corrected.meta["compatibility"]})
    save_figure(plot_compatibility(res), out / "compatibility.png")
    errors = table[table.parameter.isin(list(ERRORS))]
    return {"command": "check", "flight": str(path), "start_s": res.start_s, "end_s": res.end_s,
            "seconds": round(res.seconds, 2), "iterations": res.iterations,
            "estimates": {r.parameter: {"unit": r.unit, "estimate": float(r.estimate),
                                        "std_conventional": float(r.std_conventional),
                                        "std_corrected": float(r.std_corrected)} for r in errors.itertuples()},
            "residual_rms": res.residual_rms,
            "outputs": ["flight.csv (corrected)", "flight.json", "table.csv", "table.md", "compatibility.png",
                        "summary.json"]}


# --------------------------------------------------------------------------- model
def cmd_model(args) -> dict:
    """Characteristic functions of a parameter set against Mach, with 1-sigma bands."""
    import numpy as np
    import pandas as pd

    from .aero import StructuredAeroModel
    from .catalog import GAIN_INDEX, GAIN_NAMES
    from .fileio import atomic_write_text
    from .params import ParameterSet
    from .report import MAIN_GAINS, plot_characteristic_functions, save_figure
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    model = StructuredAeroModel(params)
    mach = np.linspace(args.mach_min, args.mach_max, args.points)
    gains = model.gains(mach)
    sigma = model.gain_uncertainty(mach)
    out = args.out
    frame = pd.DataFrame(gains, columns=list(GAIN_NAMES))
    frame.insert(0, "mach", mach)
    atomic_write_text(out / "gains.csv", frame.to_csv(index=False, float_format="%.10g"))
    fig = plot_characteristic_functions(mach, [(params.name or params_path.name, gains, sigma)],
                                        MAIN_GAINS, GAIN_INDEX)
    save_figure(fig, out / "characteristic_functions.png")
    cla = gains[:, GAIN_INDEX["CL.F_uw"]]
    cma = gains[:, GAIN_INDEX["Cm.F_uw"]]
    return {
        "command": "model", "vehicle": vehicle.name, "params": str(params_path),
        "n_gains": len(GAIN_NAMES), "n_parameters": int(params.values.size),
        "n_free": int(params.free.sum()),
        "CL_alpha_per_rad_at_mach_0.3": float(np.interp(0.3, mach, cla)),
        "mach_of_max_CL_alpha": float(mach[np.argmax(cla)]),
        "Cm_alpha_per_rad_at_mach_0.6": float(np.interp(0.6, mach, cma)),
        "Cm_alpha_per_rad_at_mach_1.2": float(np.interp(1.2, mach, cma)),
        "outputs": ["gains.csv", "characteristic_functions.png", "summary.json"],
    }


# --------------------------------------------------------------------------- xml
def cmd_xml(args) -> dict:
    """Generate a validated JSBSim aircraft file of the structured model (analytic, tabulated or callback)."""
    from .jsbsim.build import write_aircraft
    from .params import ParameterSet
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    built = write_aircraft(vehicle, params, args.mode, args.out, tol=args.tol)
    summary = {"command": "xml", "vehicle": vehicle.name, "params": str(params_path)}
    summary.update(built.summary())
    summary["outputs"] = [built.path.name, "summary.json"]
    return summary


# --------------------------------------------------------------------------- simulate
def cmd_simulate(args) -> dict:
    """Open-loop JSBSim run driven by prescribed surface (and optional external-force) histories."""
    import numpy as np

    from .aero import StructuredAeroModel
    from .flightdata import CHANNELS, IC_ORDER, FlightData, read_initial_conditions
    from .jsbsim.build import write_aircraft
    from .jsbsim.simulator import EXTERNAL_INPUTS, Simulator
    from .params import ParameterSet
    from .report import plot_time_histories, save_figure
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    inputs = FlightData.read_csv(args.inputs)
    frame = inputs.frame
    surf_cols = [f"{s.name}_rad" for s in vehicle.surfaces]
    known = set(CHANNELS) | set(surf_cols) | set(EXTERNAL_INPUTS)
    unknown = [c for c in frame.columns if c not in known]
    if unknown:
        raise AerosimError(f"{args.inputs}: unknown column(s) {', '.join(unknown)}; surfaces are "
                           f"{', '.join(surf_cols)}, external inputs {', '.join(EXTERNAL_INPUTS)}, "
                           f"other columns must be canonical channels")
    if not any(c in frame.columns for c in surf_cols):
        raise AerosimError(f"{args.inputs}: no surface column; expected any of {', '.join(surf_cols)}")
    if args.ic is not None:
        initial = read_initial_conditions(args.ic)
    else:
        initial = {k: float(frame[k].iloc[0]) for k in IC_ORDER if k in frame.columns}
        missing = [k for k in ("h_m", "alpha_rad", "theta_rad") if k not in initial]
        if missing or not ({"mach", "tas_m_s"} & set(initial)):
            raise AerosimError(f"{args.inputs}: no --ic file and the first row lacks "
                               f"{', '.join(missing or ['mach or tas_m_s'])}; give --ic FILE")
    t0 = float(frame["time_s"].iloc[0])
    t_end = args.t_end if args.t_end is not None else float(frame["time_s"].iloc[-1]) - t0
    surfaces = frame[["time_s"] + [c for c in surf_cols if c in frame.columns]].copy()
    surfaces["time_s"] -= t0
    ext_cols = [c for c in EXTERNAL_INPUTS if c in frame.columns]
    external = None
    if ext_cols:
        external = frame[["time_s"] + ext_cols].copy()
        external["time_s"] -= t0
    built = write_aircraft(vehicle, params, args.mode, args.out / "jsbsim", tol=args.tol)
    model = StructuredAeroModel(params) if args.mode == "callback" else None
    sim = Simulator(built.path, vehicle, model=model, dt=args.dt, check_load=False)
    import time as _time

    start = _time.perf_counter()
    result = sim.run(initial, t_end, surfaces, surface_input=args.surface_input, external=external)
    run_s = _time.perf_counter() - start
    data = result.data.frame.copy()
    data["time_s"] += t0
    FlightData(data, result.data.meta).to_csv(args.out / "simulation.csv")
    series = [("simulated", data)]
    measured = [c for c in ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad",
                            "theta_rad", "mach", "h_m") if c in frame.columns]
    rms = {}
    if measured:
        series.append(("input file", frame))
        for c in measured:
            ref = np.interp(data["time_s"], frame["time_s"], frame[c])
            rms[f"rms_{c}"] = float(np.sqrt(np.mean((data[c].to_numpy() - ref) ** 2)))
    title = (f"{vehicle.name}: open-loop JSBSim run ({args.mode}), inputs {Path(args.inputs).name}")
    save_figure(plot_time_histories(series, title), args.out / "time_histories.png")
    last = data.iloc[-1]
    summary = {
        "command": "simulate", "vehicle": vehicle.name, "params": str(params_path),
        "inputs": str(args.inputs), "mode": args.mode, "coupling": result.coupling,
        "surface_input": args.surface_input, "dt_s": result.dt_s, "steps": result.steps,
        "stop_reason": result.stop_reason, "duration_s": float(last["time_s"] - t0),
        "steps_per_s": result.steps / run_s if run_s > 0 else None,
        "final_h_m": float(last["h_m"]), "final_mach": float(last["mach"]),
        "final_alpha_deg": float(np.degrees(last["alpha_rad"])),
        "max_abs_alpha_deg": float(np.degrees(np.max(np.abs(data["alpha_rad"])))),
        "max_abs_beta_deg": float(np.degrees(np.max(np.abs(data["beta_rad"])))),
        "aircraft_file": str(built.path),
        "max_rel_coeff_error": built.report.max_rel_coeff_error if built.report else None,
        **rms,
        "outputs": ["simulation.csv", "time_histories.png", "jsbsim/", "summary.json"],
    }
    return summary


# --------------------------------------------------------------------------- identify
def cmd_identify_preflight(args) -> dict:
    """Fit the structured model to a tabular aerodynamic database (Eq. 32), stage by stage."""
    from .adb import AeroDatabase
    from .fileio import atomic_write_text
    from .ident.preflight import fit_preflight
    from .params import ParameterSet
    from .report import plot_database_fit, save_figure
    from .vehicle import Vehicle

    aircraft, _ = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    adb_dir = args.adb or aircraft / "adb"
    db = AeroDatabase.load(adb_dir)
    prior_path = args.prior or aircraft / "params" / "prior.json"
    prior = ParameterSet.load(prior_path)
    params, report = fit_preflight(db, prior, progress=lambda stage, r: print(
        f"  stage {stage:11s} {len(r.parameters):4d} parameters, {r.rows:5d} rows, {r.seconds:5.1f} s",
        file=sys.stderr, flush=True))
    params.name = f"{vehicle.name} preflight (fit to {Path(adb_dir).name})"
    out = args.out
    params.save(out / "params.json")
    atomic_write_text(out / "fit_report.csv", report.table().to_csv(float_format="%.4f"))
    atomic_write_text(out / "fit_report.md", report.markdown() + "\n")
    save_figure(plot_database_fit(db, params), out / "database_fit.png")
    return {"command": "identify preflight", "vehicle": vehicle.name, "database": str(adb_dir),
            "prior": str(prior_path), "rows": len(db),
            "fit_error_pct": {c: {"max": round(report.max_error_pct[c], 4), "rms": round(report.rms_error_pct[c], 4)}
                              for c in report.max_error_pct},
            "stages": [{"stage": r.name, "parameters": len(r.parameters), "rows": r.rows,
                        "seconds": round(r.seconds, 2)} for r in report.stages],
            "outputs": ["params.json", "fit_report.csv", "fit_report.md", "database_fit.png", "summary.json"]}


def _flight_file(path: Path) -> Path:
    """A flight folder's flight.csv (or flight.parquet), or the file itself."""
    if path.is_dir():
        for name in ("flight.csv", "flight.parquet"):
            if (path / name).is_file():
                return path / name
        return path / "flight.csv"
    return path


def _corrected_by_check(path: Path) -> bool:
    """Whether ``path`` (a flight folder or file) was written by ``aerosim check`` (its flight.json says so)."""
    import json

    meta = (path if path.is_dir() else path.parent) / "flight.json"
    try:
        return json.loads(meta.read_text(encoding="utf-8")).get("corrected_by") == "aerosim check"
    except (OSError, ValueError, AttributeError):
        return False


def _segments(args, flights) -> list:
    """The manoeuvres of ``--segment START:END`` (repeatable) over the flights given."""
    from .ident.output_error import Manoeuvre

    segs = []
    for text in args.segment or []:
        try:
            a, b = (float(x) for x in text.split(":"))
        except ValueError:
            raise AerosimError(f"--segment {text!r}: expected START:END in seconds, e.g. 2.5:60") from None
        segs.append((a, b))
    if not segs:
        return [Manoeuvre(f, float(f.time_s[0]), float(f.time_s[-1]), p.stem if p.is_file() else p.name)
                for p, f in flights]
    if len(flights) == 1:
        (p, f), = flights
        return [Manoeuvre(f, a, b, f"{p.name} {a:g}-{b:g} s") for a, b in segs]
    if len(segs) != len(flights):
        raise AerosimError(f"{len(flights)} flights and {len(segs)} --segment: give one segment per flight, "
                           "or several segments of one flight")
    return [Manoeuvre(f, a, b, f"{p.name} {a:g}-{b:g} s") for (p, f), (a, b) in zip(flights, segs)]


def cmd_identify_flight(args) -> dict:
    """Postflight identification from flight data: the paper's two-step method (UKF reconstruction,
    Cramér-Rao selection, update) or output error (replay residuals, Gauss-Newton / LM)."""
    from .fileio import atomic_write_text
    from .flightdata import FlightData
    from .ident.postflight import identify_flight, window_half
    from .params import ParameterSet
    from .report import plot_reconstruction, save_figure
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    prior = ParameterSet.load(params_path)
    flights = [(Path(p), FlightData.read(_flight_file(Path(p)))) for p in args.flight]
    if args.method == "output-error":
        return _identify_output_error(args, vehicle, prior, params_path, flights)
    if len(flights) > 1:
        raise AerosimError("the two-step method identifies from one flight; give one, or use --method output-error")
    path, flight = flights[0]
    windows = None
    if args.segment:
        windows = {f"segment {i + 1}": (m.start, m.end, window_half(flight, vehicle, m.start, m.end))
                   for i, m in enumerate(_segments(args, flights))}
    res = identify_flight(flight, vehicle, prior, windows=windows, max_relative_bound=args.max_relative_bound,
                          max_correlation=args.max_correlation, carry_joint=not args.hold_unidentified)
    out = args.out
    res.params.save(out / "params.json")
    table = res.table()
    atomic_write_text(out / "table.csv", table.to_csv(index=False, float_format="%.6g"))
    md = ["| parameter | window | preflight | estimate | σ conventional | σ corrected |", "|---|---|---:|---:|---:|---:|"]
    md += [f"| {r.parameter} | {r.window} | {r.preflight:.4g} | {r.estimate:.4g} | {r.std_conventional:.2g} | "
           f"{r.std_corrected:.2g} |" for r in table.itertuples()]
    atomic_write_text(out / "table.md", "\n".join(md) + "\n")
    rej = [{"parameter": n, "window": w.name, "reason": why} for w in res.windows.values() for n, why in w.rejected.items()]
    import pandas as pd

    atomic_write_text(out / "rejected.csv", pd.DataFrame(rej).to_csv(index=False))
    FlightData(res.reconstruction.frame, {}).to_csv(out / "reconstruction.csv")
    save_figure(plot_reconstruction(res, vehicle, flight), out / "coefficients.png")
    return {"command": "identify flight", "flight": str(path), "prior": str(params_path),
            "reconstruction_s": round(res.reconstruction.seconds, 3),
            "covariance_repairs": res.reconstruction.repairs,
            "selected": int(len(table)), "rejected": len(rej),
            "table": [{k: (float(v) if isinstance(v, (int, float)) else v) for k, v in r.items()}
                      for r in table.to_dict("records")],
            "outputs": ["params.json", "table.csv", "table.md", "rejected.csv", "reconstruction.csv",
                        "coefficients.png", "summary.json"]}


def _identify_output_error(args, vehicle, prior, params_path, flights) -> dict:
    import pandas as pd

    from .fileio import atomic_write_text
    from .ident.output_error import identify_output_error
    from .report import plot_output_error, save_figure

    manoeuvres = _segments(args, flights)
    names = [n.strip() for n in args.estimate.split(",")] if args.estimate else None
    t0 = time.perf_counter()

    def progress(k, cost, replays):
        print(f"  pass {k + 1}: cost {cost:.4g} per residual, {replays} replays, {time.perf_counter() - t0:.1f} s",
              file=sys.stderr, flush=True)

    kw = {}
    if args.biases is not None:
        kw["biases"] = () if args.biases.strip().lower() == "none" else tuple(c.strip() for c in args.biases.split(","))
    elif all(_corrected_by_check(p) for p, _ in flights):
        kw["biases"] = ()   # the compatibility check removed the sensor biases: estimating them again
        print("  flights corrected by aerosim check: no output biases estimated (--biases to choose)",
              file=sys.stderr)
    res = identify_output_error(manoeuvres, vehicle, prior, names=names, window_s=args.window, **kw,
                                max_relative_bound=args.max_relative_bound, max_correlation=args.max_correlation,
                                workers=args.workers, progress=progress)
    out = args.out
    res.params.save(out / "params.json")
    table = res.table()
    table["identified"] = [n in res.identified for n in res.names]
    table["note"] = [res.rejected.get(n, "") for n in res.names]
    atomic_write_text(out / "table.csv", table.to_csv(index=False, float_format="%.6g"))
    md = ["| parameter | start | estimate | σ conventional | σ corrected | identified |",
          "|---|---:|---:|---:|---:|---|"]
    md += [f"| {r.parameter} | {r.start:.4g} | {r.estimate:.4g} | {r.std_conventional:.2g} | {r.std_corrected:.2g} | "
           f"{'yes' if r.identified else 'no: ' + r.note} |" for r in table.itertuples()]
    atomic_write_text(out / "table.md", "\n".join(md) + "\n")
    atomic_write_text(out / "correlation.csv", pd.DataFrame(res.correlation, index=res.names,
                                                           columns=res.names).to_csv(float_format="%.4f"))
    save_figure(plot_output_error(res), out / "output_error.png")
    return {"command": "identify flight", "method": "output-error", "prior": str(params_path),
            "manoeuvres": [{"label": m.label, "start_s": m.start, "end_s": m.end} for m in manoeuvres],
            "estimated": len(res.names), "identified": len(res.identified), "replays": res.replays,
            "iterations": res.iterations, "fit_seconds": round(res.seconds, 2),
            "cost_per_residual": res.cost_history, "tic": res.tic, "residual_rms": res.residual_rms,
            "table": [{k: _json_number(v) for k, v in r.items()} for r in table.to_dict("records")],
            "outputs": ["params.json", "table.csv", "table.md", "correlation.csv", "output_error.png", "summary.json"]}


def _json_number(v):
    """A table cell for summary.json: floats as floats, a non-finite bound as null."""
    import math

    if isinstance(v, bool) or not isinstance(v, (int, float)) and not hasattr(v, "dtype"):
        return v
    x = float(v)
    return x if math.isfinite(x) else None


# --------------------------------------------------------------------------- replay
def cmd_replay(args) -> dict:
    """Open-loop replay driven by the measured surfaces, compared with the flight (Fig. 15)."""
    import pandas as pd

    from .fileio import atomic_write_text
    from .params import ParameterSet
    from .replay import compare, plot_replays, plot_residuals, replay
    from .report import save_figure
    from .vehicle import Vehicle

    aircraft, _ = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    path, flight, start, end, recon = _flight_segment(args)
    param_files = args.params or [aircraft / "params" / "preflight.json"]
    labels = []
    for p in param_files:
        label = Path(p).parent.name if Path(p).stem == "params" else Path(p).stem
        while label in labels:
            label += "'"
        labels.append(label)
    runs = [replay(flight, vehicle, ParameterSet.load(p), start, end, window=args.window, label=lab,
                   mode=args.mode, reconstruction=recon) for p, lab in zip(param_files, labels)]
    overall = compare(flight, runs)
    per_window = compare(flight, runs, per_window=True) if args.window else pd.DataFrame()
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
            "steps": {r.label: r.steps for r in runs},
            "outputs": ["replay.png", "residuals.png", "metrics.csv", "summary.json"]}


# --------------------------------------------------------------------------- diagnose
def cmd_diagnose(args) -> dict:
    """Diagnose the sim-to-real gap: where it lies, which unmodelled effect causes it, how far it
    shrinks once added (held-out data). With --bench: the withheld-effect benchmark suite."""
    import json

    from .fileio import atomic_write_text
    from .report import save_figure

    out = args.out
    if args.bench:
        from .gap.bench import SCENARIOS, run_benchmark, table

        unknown = [n for n in (args.scenario or []) if n not in SCENARIOS]
        if unknown:
            raise AerosimError(f"unknown benchmark scenario(s) {', '.join(unknown)}; scenarios are {', '.join(SCENARIOS)}")
        summary = run_benchmark(out, seed=args.seed, scenarios=args.scenario, progress=print)
        atomic_write_text(out / "benchmark.md", "# Gap-diagnosis benchmark\n\n" + table(summary))
        summary = json.loads(json.dumps(summary, default=float))
        return {"command": "diagnose --bench", **summary, "outputs": ["benchmark.md", "summary.json"]}
    if args.flight is None:
        raise AerosimError("diagnose: give a FLIGHT (folder or CSV), or --bench")
    from .flightdata import FlightData
    from .gap import diagnose
    from .gap.report import markdown, plot_before_after, plot_hysteresis, plot_ranking, plot_residual_map
    from .params import ParameterSet
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)

    def read(path: Path) -> FlightData:
        return FlightData.read(_flight_file(path))

    flight = read(Path(args.flight))
    holdout = read(Path(args.holdout)) if args.holdout is not None else None
    params = ParameterSet.load(params_path)
    diag = diagnose(flight, vehicle, params, holdout=holdout, split_s=args.split, start=args.start, end=args.end,
                    candidates=args.candidate, max_effects=args.max_effects,
                    progress=lambda m: print(f"  {m}", flush=True))
    save_figure(plot_residual_map(diag), out / "residual_map.png")
    save_figure(plot_ranking(diag), out / "ranking.png")
    save_figure(plot_before_after(diag), out / "before_after.png")
    save_figure(plot_hysteresis(diag, vehicle), out / "hysteresis.png")
    atomic_write_text(out / "report.md", markdown(diag, Path(args.flight).name))
    atomic_write_text(out / "regions.csv", __import__("pandas").DataFrame(diag.regions).to_csv(index=False))
    summary = json.loads(json.dumps(diag.summary(), default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    return {"command": "diagnose", "flight": str(args.flight), "params": str(params_path),
            "holdout": str(args.holdout) if args.holdout else None, **summary,
            "outputs": ["report.md", "residual_map.png", "hysteresis.png", "ranking.png", "before_after.png",
                        "regions.csv",
                        "summary.json"]}


# --------------------------------------------------------------------------- bench
def cmd_bench(args) -> dict:
    """The speed benchmark: JSBSim steps/s of the FTB1 files against x24b and ball, model
    evaluation, replay against a bare JSBSim loop, the step-1 UKF against a plain filterpy loop,
    the preflight fit, one diagnosis, and a Monte Carlo on one and two workers — side by side in
    one run, as ratios."""
    import json

    from .bench import run_bench, table
    from .fileio import atomic_write_text

    res = run_bench(args.out, quick=args.quick, progress=lambda m: print(f"  {m}", flush=True))
    md = table(res)
    atomic_write_text(args.out / "bench.md", "# aerosim bench\n\n" + md)
    print(md)
    res = json.loads(json.dumps(res, default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    return {"command": "bench", **res, "outputs": ["bench.md", "summary.json"]}


# --------------------------------------------------------------------------- montecarlo
def cmd_montecarlo(args) -> dict:
    """Monte Carlo dispersion: replay the flight with N parameter sets drawn from the parameters'
    1 sigma; percentile bands of every channel and the share of the flight inside the 95 % band.
    A local process pool by default, a Dask cluster with --scheduler ADDRESS; same bands for the
    same seed either way."""
    from .fileio import atomic_write_text
    from .montecarlo import plot_bands, run_montecarlo
    from .params import ParameterSet
    from .report import save_figure
    from .vehicle import Vehicle

    aircraft, params_path = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    path, flight, start, end, recon = _flight_segment(args)
    out = args.out
    res = run_montecarlo(flight, vehicle, params, args.n, out, start, end, window=args.window,
                         reconstruction=recon, seed=args.seed, scheduler=args.scheduler, workers=args.workers,
                         progress=True)
    atomic_write_text(out / "bands.csv", res.bands_frame().to_csv(index=False, float_format="%.7g"))
    save_figure(plot_bands(res), out / "bands.png")
    return {"command": "montecarlo", "flight": str(path), "params": str(params_path), "seed": args.seed,
            "start_s": start, "end_s": end, "window_s": args.window, **res.summary(),
            "outputs": ["bands.png", "bands.csv", "draws.npy", "summary.json"]}


# --------------------------------------------------------------------------- study
def cmd_study(args) -> dict:
    """The paper's whole chain on the shipped data: preflight database and fit, synthetic DTFT1 and
    DTFT2, Cramér-Rao selection and two-step update on DTFT1, replays, DTFT2 prediction, and the
    gap diagnosis of a DTFT1 flight with a withheld effect; one HTML report. Stages whose inputs
    are unchanged come from the cache in <out>/.cache."""
    import json

    from .study import StudyConfig, run_study
    from .study.report import write_report

    aircraft, _ = _resolve(args)
    config = StudyConfig.reduced(aircraft) if args.reduced else StudyConfig(aircraft)
    config.effect = args.effect
    out = args.out
    result = run_study(config, None if args.no_cache else out / ".cache",
                       progress=lambda m: print(f"  {m}", flush=True))
    print("  report         writing figures, report.html ...", flush=True)
    summary = write_report(result, out, browser_check=not args.no_browser_check)
    check = summary.get("browser_check", {})
    if check.get("ran"):
        print(f"  browser check  {'ok' if check.get('ok') else 'PROBLEM'}: {check.get('images')} figures, "
              f"{check.get('broken')} broken, overflow {check.get('page_overflow_px')} px")
    summary = json.loads(json.dumps(summary, default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    summary["outputs"] = ["report.html", "report.md", "summary.json", "table1.csv", "preflight_fit.csv",
                          "replay_dtft1_tic.csv", "predict_dtft2_tic.csv", "*.png"]
    return summary


# --------------------------------------------------------------------------- world
def cmd_world_adb(args) -> dict:
    """Write the synthetic stand-in of the preflight aerodynamic database (aerosim.world)."""
    from .vehicle import Vehicle
    from .world.adb_standin import README, build_database

    aircraft, _ = _resolve(args)
    vehicle = Vehicle.load(aircraft)
    db = build_database(vehicle)
    db.save(args.out, README)
    return {"command": "world adb", "vehicle": vehicle.name, "rows": len(db),
            "sweeps": {k: int((db.frame["sweep"] == k).sum()) for k in db.sweep_names},
            "outputs": ["adb.csv", "adb.json", "README.md", "summary.json"]}


def cmd_world_fly(args) -> dict:
    """Fly a synthetic DTFT flight: measured channels, public metadata, and the truth apart."""
    import numpy as np

    from .report import plot_time_histories, save_figure
    from .world import fly

    aircraft, _ = _resolve(args)
    flight = fly(args.scenario, effects=args.effect or (), seed=args.seed, aircraft_dir=aircraft,
                 noise=not args.no_noise)
    flight.write(args.out)
    m = flight.measured.frame
    t = m["time_s"].to_numpy()
    panels = (("alpha_rad", r"$\alpha$ [deg]", 180 / np.pi), ("mach", "Mach [-]", 1.0),
              ("h_m", "h [km]", 1e-3), ("q_rad_s", "q [deg/s]", 180 / np.pi),
              ("theta_rad", r"$\theta$ [deg]", 180 / np.pi), ("az_m_s2", "$a_z$ [m/s$^2$]", 1.0),
              ("beta_rad", r"$\beta$ [deg]", 180 / np.pi), ("phi_rad", r"$\phi$ [deg]", 180 / np.pi),
              ("elevon_left_rad", "left elevon [deg]", 180 / np.pi))
    effects = ", ".join(args.effect) if args.effect else "none"
    save_figure(plot_time_histories([("measured", m)], f"synthetic {args.scenario.upper()} flight "
                                    f"(seed {args.seed}, effects: {effects})", panels), args.out / "flight.png")
    window = (t >= 20) & (t <= 38)
    return {
        "command": "world fly", "scenario": args.scenario, "seed": args.seed, "effects": flight.truth["effects"],
        "rows": len(m), "duration_s": float(t[-1]), "rate_hz": flight.meta["rate_hz"],
        "mach_at_17s": float(np.interp(17.0, t, m["mach"])),
        "peak_mach_before_40s": float(m["mach"][t < 40].max()),
        "alpha_deg_20_38s": [float(np.degrees(m["alpha_rad"][window].min())),
                             float(np.degrees(m["alpha_rad"][window].max()))] if window.any() else None,
        "outputs": ["flight.csv", "flight.json", "flight.png", "truth/truth.json", "truth/clean.csv", "summary.json"],
    }


def cmd_world_effects(args) -> dict:
    """List the effects a synthetic flight can include, with their parameters and defaults."""
    from .world.effects import EFFECTS

    lines = []
    for e in EFFECTS.values():
        lines.append(f"{e.name}  [{e.category}]  {e.description}")
        for k, p in e.parameters.items():
            star = " (=VALUE)" if k == e.primary else ""
            lines.append(f"    {k}{star} = {p.default:g} {p.unit}  {p.description}")
    print("\n".join(lines))
    print("\nuse: --effect NAME, --effect NAME=VALUE (sets the marked parameter), "
          "--effect NAME:param=value,param=value")
    return {"command": "world effects",
            "effects": {e.name: {"category": e.category, "primary": e.primary,
                                 "parameters": {k: p.default for k, p in e.parameters.items()}}
                        for e in EFFECTS.values()}}


# --------------------------------------------------------------------------- entry point
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="aerosim",
        description="Identify, validate and diagnose the structured aerodynamic model of a "
                    "re-entry test vehicle, with JSBSim.")
    parser.add_argument("--version", action="version", version=f"aerosim {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("model", help="characteristic functions of a parameter set vs Mach",
                       description=cmd_model.__doc__)
    _add_aircraft(p)
    p.add_argument("--mach-min", type=float, default=0.0)
    p.add_argument("--mach-max", type=float, default=2.0)
    p.add_argument("--points", type=int, default=401)
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_model)

    p = sub.add_parser("xml", help="generate a validated JSBSim aircraft file", description=cmd_xml.__doc__)
    _add_aircraft(p)
    _add_mode(p)
    p.add_argument("--out", type=Path, required=True, help="output folder (gets <name>.xml)")
    p.set_defaults(func=cmd_xml)

    p = sub.add_parser("simulate", help="open-loop JSBSim run from surface time histories",
                       description=cmd_simulate.__doc__)
    _add_aircraft(p)
    _add_mode(p)
    p.add_argument("--inputs", type=Path, required=True,
                   help="CSV with time_s and <surface>_rad columns (optional fx_n..mz_nm external inputs)")
    p.add_argument("--ic", type=Path, default=None,
                   help="initial conditions (TOML/JSON of canonical channels); default: the "
                        "first row of --inputs")
    p.add_argument("--surface-input", choices=("position", "command"), default="position",
                   help="the surface columns are positions (actuators switched off) or commands")
    p.add_argument("--dt", type=_positive, default=0.005, help="integration step [s] (default 0.005)")
    p.add_argument("--t-end", type=_positive, default=None, help="duration [s] (default: the inputs' span)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("import", help="import a flight log (CSV/Parquet) through a channel map", description=cmd_import.__doc__)
    p.add_argument("log", type=Path, help="the log: .csv, or .parquet/.pq")
    p.add_argument("--map", type=Path, required=True, help="channel map (TOML): source column and unit of each channel")
    p.add_argument("--for", dest="for_job", action="append", choices=("replay", "identify", "check", "output-error"),
                   help="check that the channels this job needs are present (repeatable; with --aircraft, "
                        "also the vehicle's surfaces and thrust)")
    p.add_argument("--aircraft", type=_aircraft_dir, default=None, help="vehicle folder, for --for")
    p.add_argument("--format", choices=("csv", "parquet"), default="csv", help="output format (default csv)")
    p.add_argument("--out", type=Path, required=True, help="output folder (flight.csv or flight.parquet, summary.json)")
    p.set_defaults(func=cmd_import, command="import")

    p = sub.add_parser("check", help="data compatibility: sensor biases, scale factors, delays from the kinematics",
                       description=cmd_check.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (flight.csv) or CSV/Parquet file")
    _add_aircraft(p, params=False)
    p.add_argument("--start", type=float, default=None, help="start of the stretch checked [s] (default: flight start)")
    p.add_argument("--end", type=float, default=None, help="end [s] (default: flight end)")
    p.add_argument("--estimate", default=None, metavar="NAME,...",
                   help="error parameters to estimate (default all: b_p,b_q,b_r,b_ax,b_ay,b_az,b_alpha,k_alpha,"
                        "b_beta,k_beta,b_tas,k_tas,tau_air,w_n,w_e)")
    p.add_argument("--out", type=Path, required=True, help="output folder (corrected flight.csv, table, figure)")
    p.set_defaults(func=cmd_check, command="check")

    ident = sub.add_parser("identify", help="preflight fit to a database; postflight update from a flight",
                           description="Identification of the structured model (the paper's Sec. IV).")
    isub = ident.add_subparsers(dest="identify_command", required=True, metavar="IDENTIFY_COMMAND")
    p = isub.add_parser("preflight", help="fit the model to the preflight database (Eq. 32)",
                        description=cmd_identify_preflight.__doc__)
    _add_aircraft(p, params=False)
    p.add_argument("--adb", type=Path, default=None, help="database folder (default: <aircraft>/adb)")
    p.add_argument("--prior", type=Path, default=None, help="starting parameter set (default: <aircraft>/params/prior.json)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_identify_preflight, command="identify preflight")
    p = isub.add_parser("flight", help="postflight identification from flight data (two-step or output error)",
                        description=cmd_identify_flight.__doc__)
    p.add_argument("flight", type=Path, nargs="+", help="flight folder(s) (flight.csv) or CSV/Parquet file(s)")
    _add_aircraft(p)
    p.add_argument("--method", choices=("two-step", "output-error"), default="two-step",
                   help="the paper's two-step UKF method (default) or output error on the replay")
    p.add_argument("--segment", action="append", metavar="START:END",
                   help="manoeuvre(s) to fit [s] (repeatable; default: each flight whole)")
    p.add_argument("--window", type=_positive, default=None,
                   help="output error: restart the replay from the flight's state every WINDOW s (unstable vehicles)")
    p.add_argument("--estimate", default=None, metavar="NAME,...",
                   help="output error: the parameters to estimate (default: every free F0/Fsup the manoeuvres excite)")
    p.add_argument("--workers", type=int, default=None, help="output error: processes for the sensitivities (default 2)")
    p.add_argument("--biases", default=None, metavar="CHANNEL,...|none",
                   help="output error: channels whose output bias is estimated (default: the vanes, airspeed, gyros "
                        "and accelerometers; none for a flight aerosim check has corrected)")
    p.add_argument("--max-relative-bound", type=_positive, default=0.2,
                   help="largest corrected Cramér-Rao bound / |prior value| of an identifiable parameter")
    p.add_argument("--max-correlation", type=_positive, default=0.9, help="largest |correlation| kept")
    p.add_argument("--hold-unidentified", action="store_true",
                   help="keep the excited but not identifiable parameters at their prior values, as the "
                        "paper does (default: their joint-fit values, which replay the flight better)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_identify_flight, command="identify flight")

    p = sub.add_parser("replay", help="open-loop replay driven by the measured surfaces", description=cmd_replay.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (flight.csv) or CSV file")
    p.add_argument("--aircraft", type=_aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    p.add_argument("--params", type=Path, action="append", default=None,
                   help="parameter set to replay (repeatable; default <aircraft>/params/preflight.json)")
    p.add_argument("--window", type=_positive, default=None, help="restart from the flight's state every SECONDS")
    p.add_argument("--start", type=float, default=None, help="start time [s] (default: the flight's first)")
    p.add_argument("--end", type=float, default=None, help="end time [s] (default: the flight's last)")
    p.add_argument("--reconstruction", type=Path, default=None,
                   help="step-1 reconstruction CSV (identify flight's reconstruction.csv) for the initial states")
    p.add_argument("--mode", choices=("analytic", "tabulated"), default="tabulated")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_replay, command="replay")

    p = sub.add_parser("diagnose", help="sim-to-real gap: where, which unmodelled effect, how far it shrinks",
                       description=cmd_diagnose.__doc__)
    p.add_argument("flight", type=Path, nargs="?", default=None, help="flight folder (flight.csv) or CSV file")
    p.add_argument("--aircraft", type=_aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    p.add_argument("--params", type=Path, default=None,
                   help="parameter set of the model (default <aircraft>/params/preflight.json)")
    held = p.add_mutually_exclusive_group()
    held.add_argument("--holdout", type=Path, default=None, help="a second flight to score the candidates on")
    held.add_argument("--split", type=float, default=None, metavar="T",
                      help="fit before T seconds, score after (default: 2-fold CV over interleaved 1-s blocks)")
    p.add_argument("--start", type=float, default=None, help="start [s] (default: where qbar >= 10 %% of its peak)")
    p.add_argument("--end", type=float, default=None, help="end [s]")
    p.add_argument("--candidate", action="append", default=None, metavar="NAME",
                   help="restrict to these candidate effects (repeatable; default: the whole library)")
    p.add_argument("--max-effects", type=int, default=2, help="effects added one after the other at most (default 2)")
    p.add_argument("--bench", action="store_true", help="run the withheld-effect benchmark instead")
    p.add_argument("--scenario", action="append", default=None, help="--bench: only these scenarios (repeatable)")
    p.add_argument("--seed", type=int, default=0, help="--bench: seed of the run (default 0)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_diagnose, command="diagnose")

    p = sub.add_parser("bench", help="the speed benchmark, side by side as ratios", description=cmd_bench.__doc__)
    p.add_argument("--quick", action="store_true", help="coarse preflight fit and 100 Monte Carlo draws")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("montecarlo", help="dispersion: replays with parameters drawn from their 1 sigma, bands",
                       description=cmd_montecarlo.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (with flight.csv) or CSV")
    _add_aircraft(p)
    p.add_argument("-n", type=int, default=200, help="number of draws (default 200)")
    p.add_argument("--start", type=float, default=None)
    p.add_argument("--end", type=float, default=None)
    p.add_argument("--window", type=_positive, default=None, help="restart every WINDOW s from the flight's state")
    p.add_argument("--reconstruction", type=Path, default=None,
                   help="step-1 reconstruction CSV for the restarts' initial states")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (default: a local process pool)")
    p.add_argument("--workers", type=int, default=None, help="local pool size (default: all cores)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_montecarlo)

    p = sub.add_parser("study", help="the whole chain on the shipped data, with an HTML report (the main job)",
                       description=cmd_study.__doc__)
    _add_aircraft(p, params=False)
    p.add_argument("--out", type=Path, default=Path("out/study"), help="output folder (default out/study)")
    p.add_argument("--effect", default="unsteady",
                   help="the effect withheld from the model in the diagnosed flight (default unsteady; "
                        "see aerosim world effects)")
    p.add_argument("--reduced", action="store_true",
                   help="short DTFT2, coarse database grids, two candidate effects (a quick check)")
    p.add_argument("--no-cache", action="store_true", help="recompute every stage")
    p.add_argument("--no-browser-check", action="store_true", help="skip the headless-Chromium rendering check")
    p.set_defaults(func=cmd_study)

    world = sub.add_parser("world", help="the synthetic world: preflight database stand-in, DTFT flights",
                           description="The documented stand-in for CIRA's preflight database and the "
                                       "DTFT flight data (aerosim.world).")
    wsub = world.add_subparsers(dest="world_command", required=True, metavar="WORLD_COMMAND")
    p = wsub.add_parser("adb", help="write the preflight-database stand-in", description=cmd_world_adb.__doc__)
    _add_aircraft(p, params=False)
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_world_adb, command="world adb")
    p = wsub.add_parser("fly", help="fly a synthetic DTFT1/DTFT2 flight", description=cmd_world_fly.__doc__)
    _add_aircraft(p, params=False)
    p.add_argument("--scenario", choices=("dtft1", "dtft2", "stall", "multistep"), default="dtft1",
                   help="DTFT1, the DTFT2-like flight, the quasi-steady stall manoeuvre, or (a powered vehicle) the multistep manoeuvre")
    p.add_argument("--effect", action="append", metavar="NAME[=VALUE]",
                   help="include an effect (repeatable); 'aerosim world effects' lists them")
    p.add_argument("--seed", type=int, default=0, help="sensor-noise seed (default 0)")
    p.add_argument("--no-noise", action="store_true", help="perfect sensors")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=cmd_world_fly, command="world fly")
    p = wsub.add_parser("effects", help="list the effects and their parameters", description=cmd_world_effects.__doc__)
    p.add_argument("--out", type=Path, default=None, help="also write summary.json here")
    p.set_defaults(func=cmd_world_effects, command="world effects")
    return parser


def _positive(value: str) -> float:
    try:
        x = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r} is not a number") from None
    if not x > 0:
        raise argparse.ArgumentTypeError(f"{value!r} must be > 0")
    return x


def _add_mode(p: argparse.ArgumentParser) -> None:
    p.add_argument("--mode", choices=("analytic", "tabulated", "callback"), default="analytic",
                   help="aerodynamics in JSBSim: Eq. 16 written out, Mach tables, or fed from Python")
    p.add_argument("--tol", type=_positive, default=1e-4,
                   help="tabulated mode: table error bound relative to each gain's max (default 1e-4)")


def _version() -> str:
    from . import __version__

    return __version__


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 success, 2 bad input)."""
    from .fileio import atomic_write_json

    parser = build_parser()
    args = parser.parse_args(argv)
    start = time.perf_counter()
    out = getattr(args, "out", None)
    try:
        summary = args.func(args)
        summary["wall_time_s"] = round(time.perf_counter() - start, 3)
        if out is not None:
            atomic_write_json(Path(out) / "summary.json", summary)
    except AerosimError as exc:
        print(f"aerosim {args.command}: error: {exc}", file=sys.stderr)
        return 2
    if out is not None:
        print(f"aerosim {args.command}: wrote {out}/ ({summary['wall_time_s']:.2f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Identification commands: ``aerosim identify preflight`` (fit to a database, Eq. 32) and
``aerosim identify flight`` (the two-step method, Eq. 33-34, or output error)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

from .common import AerosimError, add_aircraft, add_out, count, json_number, positive, read_flight, resolve


def cmd_identify_preflight(args) -> dict:
    """Fit the structured model to a tabular aerodynamic database (Eq. 32), stage by stage."""
    from ..adb import AeroDatabase
    from ..fileio import atomic_write_text
    from ..ident.preflight import fit_preflight
    from ..params import ParameterSet
    from ..report import plot_database_fit, save_figure
    from ..vehicle import Vehicle

    aircraft, _ = resolve(args)
    vehicle = Vehicle.load(aircraft)
    adb_dir = args.adb or aircraft / "adb"
    db = AeroDatabase.load(adb_dir)
    prior_path = args.prior or aircraft / "params" / "prior.json"
    prior = _for_vehicle(ParameterSet.load(prior_path), vehicle)
    if args.select and args.plain:
        raise AerosimError("--select fits the chosen terms with the MAP fit; it cannot be used with --plain")
    selection = None
    if args.select:
        from ..ident.selection import select_terms

        print("  selecting further terms per coefficient (held-out database error, Cramér-Rao bound) ...",
              file=sys.stderr, flush=True)
        selection = select_terms(db, prior)
        prior = selection.apply(prior)
        for c, keys in selection.terms.items():
            print(f"  {c}: + {', '.join(keys)}", file=sys.stderr, flush=True)
        for c, gains in selection.dropped.items():
            print(f"  {c}: - {', '.join(gains)} (the paper's, not determined by the database)", file=sys.stderr,
                  flush=True)
    regularise = not args.plain
    dropped = selection.dropped_gains if selection is not None else ()
    params, report = fit_preflight(db, prior, regularise=regularise, drop=dropped, progress=lambda stage, r: print(
        f"  stage {stage:11s} {len(r.parameters):4d} parameters, {r.rows:5d} rows, {r.nfev:5d} evaluations, "
        f"{r.seconds:5.1f} s{'' if r.converged else '  NOT CONVERGED (stopped at the evaluation cap)'}",
        file=sys.stderr, flush=True))
    params.name = f"{vehicle.name} preflight (fit to {Path(adb_dir).name})"
    out = args.out
    params.save(out / "params.json")
    atomic_write_text(out / "fit_report.csv", report.table().to_csv(float_format="%.4f"))
    atomic_write_text(out / "fit_report.md", report.markdown() + "\n")
    save_figure(plot_database_fit(db, params), out / "database_fit.png")
    outputs = ["params.json", "fit_report.csv", "fit_report.md", "database_fit.png"]
    if selection is not None:
        text = ("# Structure selection\n\n" + selection.markdown() + "\n\nFit error with the chosen terms:\n\n"
                + report.markdown() + "\n")
        if selection.terms:
            text += ("\nThe parameter set holds the chosen terms; the vehicle must list them for replay and "
                     "identification. Add to vehicle.toml (model_terms.toml):\n\n```toml\n" + selection.toml() + "```\n")
            atomic_write_text(out / "model_terms.toml", selection.toml())
            outputs.append("model_terms.toml")
        atomic_write_text(out / "selection.md", text)
        outputs.append("selection.md")
    summary = {"command": "identify preflight", "vehicle": vehicle.name, "database": str(adb_dir),
               "fit": "map" if regularise else "plain",
               "prior": str(prior_path), "rows": len(db),
               "fit_error_pct": {c: {"max": round(report.max_error_pct[c], 4), "rms": round(report.rms_error_pct[c], 4)}
                                 for c in report.max_error_pct},
               "stages": [{"stage": r.name, "parameters": len(r.parameters), "rows": r.rows, "evaluations": r.nfev,
                           "converged": r.converged, "seconds": round(r.seconds, 2)} for r in report.stages],
               "converged": all(r.converged for r in report.stages)}
    if selection is not None:
        summary["selection"] = selection.as_dict()
    if not args.no_limits:
        from ..ident.limits import model_limits, plot_residual_map

        print("  limits: the basis (free per-Mach fit) and Eq. 16 (every parameter at once) ...",
              file=sys.stderr, flush=True)
        limits = model_limits(db, params)
        atomic_write_text(out / "limits.md", "# Where the model cannot follow the database\n\n"
                          + limits.markdown() + "\n")
        save_figure(plot_residual_map(db, params), out / "residual_map.png")
        summary["limits"] = limits.as_dict()
        summary["limits_seconds"] = round(limits.seconds, 2)
        outputs += ["limits.md", "residual_map.png"]
    summary["outputs"] = outputs + ["summary.json"]
    return summary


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
    from ..ident.output_error import Manoeuvre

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
    from ..fileio import atomic_write_text
    from ..flightdata import FlightData
    from ..ident.postflight import identify_flight, window_half
    from ..params import ParameterSet
    from ..report import plot_reconstruction, save_figure
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)
    prior = _for_vehicle(ParameterSet.load(params_path), vehicle)
    job = "output-error" if args.method == "output-error" else "identify"
    flights = [(Path(p), read_flight(Path(p), job, vehicle)) for p in args.flight]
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


def _for_vehicle(prior, vehicle):
    """The prior with the gains of the vehicle's additional inputs, saying which were added."""
    out = vehicle.parameters_for(prior)
    new = [n for n in out.gain_names if n not in prior.gain_names]
    if new:
        print(f"  {prior.source}: no gains for {', '.join(new)} ([inputs] of {vehicle.source}); "
              f"they start at 0, F0 free", file=sys.stderr)
    return out


#: Short names of the output channels (``--outputs alpha,q,qdot``) and of the bias channels.
_SHORT = {"alpha": "alpha_rad", "beta": "beta_rad", "p": "p_rad_s", "q": "q_rad_s", "r": "r_rad_s",
          "phi": "phi_rad", "theta": "theta_rad", "tas": "tas_m_s", "ax": "ax_m_s2", "ay": "ay_m_s2",
          "az": "az_m_s2", "pdot": "pdot_rad_s2", "qdot": "qdot_rad_s2", "rdot": "rdot_rad_s2"}


def _channel(name: str) -> str:
    name = name.strip()
    return _SHORT.get(name, name)


def _identify_output_error(args, vehicle, prior, params_path, flights) -> dict:
    import pandas as pd

    from ..fileio import atomic_write_text
    from ..ident.output_error import FOLLOWED_CHANNELS, identify_output_error
    from ..report import plot_output_error, save_figure

    manoeuvres = _segments(args, flights)
    names = [n.strip() for n in args.estimate.split(",")] if args.estimate else None
    t0 = time.perf_counter()

    def progress(k, cost, replays):
        print(f"  pass {k + 1}: cost {cost:.4g} per residual, {replays} replays, {time.perf_counter() - t0:.1f} s",
              file=sys.stderr, flush=True)

    kw = {"axes": args.axes, "drive_other_axis": not args.fly_other_axis}
    choice = (args.biases or "auto").strip().lower()
    if choice == "none":
        kw["biases"] = ()
    elif choice != "auto":
        kw["biases"] = tuple(_channel(c) for c in args.biases.split(","))
    elif all(_corrected_by_check(p) for p, _ in flights):
        kw["biases"] = ()   # the compatibility check removed the sensor biases: estimating them again
        print("  flights corrected by aerosim check: no output biases estimated (--biases to choose)",
              file=sys.stderr)
    if args.outputs:
        kw["channels"] = tuple(_channel(c) for c in args.outputs.split(","))
    if args.initial_state == "fixed":
        kw["initial"] = ()
    if args.input_lowpass is not None:
        kw["lowpass"] = args.input_lowpass
    res = identify_output_error(manoeuvres, vehicle, prior, names=names, window_s=args.window, **kw,
                                max_relative_bound=args.max_relative_bound, max_correlation=args.max_correlation,
                                workers=args.workers, progress=progress)
    if res.followed:
        print(f"  the {res.followed} axis is not fitted: driven by its measured states "
              f"({', '.join(FOLLOWED_CHANNELS[res.followed])})", file=sys.stderr)
    out = args.out
    res.params.save(out / "params.json")
    from ..corrections import FILENAME, from_output_error

    from_output_error(res, manoeuvres).save(out / FILENAME)
    table = res.table()
    table["std_coloured"], table["std_input_noise"] = res.std_coloured, res.std_input_noise
    table["identified"] = [n in res.identified for n in res.names]
    table["note"] = [res.rejected.get(n, "") for n in res.names]
    atomic_write_text(out / "table.csv", table.to_csv(index=False, float_format="%.6g"))
    md = ["| parameter | start | estimate | σ conventional | σ coloured residuals | σ inputs' noise | σ corrected | "
          "identified |", "|---|---:|---:|---:|---:|---:|---:|---|"]
    md += [f"| {r.parameter} | {r.start:.4g} | {r.estimate:.4g} | {r.std_conventional:.2g} | {r.std_coloured:.2g} | "
           f"{r.std_input_noise:.2g} | {r.std_corrected:.2g} | {'yes' if r.identified else 'no: ' + r.note} |"
           for r in table.itertuples()]
    md += ["", f"σ corrected combines the bound for coloured residuals (Morelli & Klein) and the share of the "
               f"measured inputs' noise (the sensors' σ of vehicle.toml, {res.input_noise_draws} draws replayed "
               f"at the estimate; errors in the variables)."]
    biases = {}
    for (label, channel), value in res.biases.items():
        if value != 0.0:
            biases.setdefault(label, {})[channel] = value
    md += ["", "Outputs fitted: " + ", ".join(res.channels)
           + "".join(f"; {c} = {how}" for c, how in res.derived.items()) + "."]
    if res.followed:
        md += ["", f"The {res.followed} axis was not fitted: the replay drives it by its measured states "
                   f"({', '.join(FOLLOWED_CHANNELS[res.followed])}; --fly-other-axis to fly it free)."]
    md += ["", "Output biases estimated with the parameters (measured minus simulated, per manoeuvre):", "",
           "| manoeuvre | channel | bias |", "|---|---|---:|"]
    md += [f"| {label} | {c} | {v:.4g} |" for label, chans in biases.items() for c, v in chans.items()] or ["| - | none | |"]
    if res.initial_channels:
        md += ["", "Initial-state corrections estimated per replay window (added to the measured state):", "",
               "| window start [s] | " + " | ".join(res.initial_channels) + " |",
               "|---:|" + "---:|" * len(res.initial_channels)]
        md += [f"| {w['window_start_s']:.4g} | " + " | ".join(f"{w[c]:.4g}" for c in res.initial_channels) + " |"
               for w in res.initial]
    else:
        md += ["", "Initial state: the measured one, not estimated (--initial-state fixed)."]
    atomic_write_text(out / "table.md", "\n".join(md) + "\n")
    atomic_write_text(out / "correlation.csv", pd.DataFrame(res.correlation, index=res.names,
                                                           columns=res.names).to_csv(float_format="%.4f"))
    save_figure(plot_output_error(res), out / "output_error.png")
    return {"command": "identify flight", "method": "output-error", "prior": str(params_path),
            "manoeuvres": [{"label": m.label, "start_s": m.start, "end_s": m.end} for m in manoeuvres],
            "estimated": len(res.names), "identified": len(res.identified), "replays": res.replays,
            "iterations": res.iterations, "fit_seconds": round(res.seconds, 2),
            "cost_per_residual": res.cost_history, "tic": res.tic, "residual_rms": res.residual_rms,
            "table": [{k: json_number(v) for k, v in r.items()} for r in table.to_dict("records")],
            "outputs_fitted": res.channels, "outputs_derived": res.derived,
            "output_biases": biases, "biases_estimated": list(res.bias_channels),
            "initial_state": "estimated" if res.initial_channels else "fixed (the measured state)",
            "driven_by_measured_states": ({"axis": res.followed, "channels": list(FOLLOWED_CHANNELS[res.followed])}
                                          if res.followed else None),
            "input_lowpass_hz": args.input_lowpass,
            "initial_state_corrections": res.initial if res.initial_channels else [],
            "outputs": ["params.json", "corrections.json", "table.csv", "table.md", "correlation.csv",
                        "output_error.png", "summary.json"]}


def register(sub) -> None:
    ident = sub.add_parser("identify", help="preflight fit to a database; postflight update from a flight",
                           description="Identification of the structured model (the paper's Sec. IV).")
    isub = ident.add_subparsers(dest="identify_command", required=True, metavar="IDENTIFY_COMMAND")
    p = isub.add_parser("preflight", help="fit the model to the preflight database (Eq. 32)",
                        description=cmd_identify_preflight.__doc__)
    add_aircraft(p, params=False)
    p.add_argument("--adb", type=Path, default=None, help="database folder (default: <aircraft>/adb)")
    p.add_argument("--prior", type=Path, default=None, help="starting parameter set (default: <aircraft>/params/prior.json)")
    fit = p.add_mutually_exclusive_group()
    fit.add_argument("--map", action="store_true",
                     help="the converged maximum a posteriori fit (shape parameters with a prior at the starting "
                          "set's values, each stage to convergence, reproducible across machines): the default")
    fit.add_argument("--plain", action="store_true",
                     help="the plain least-squares fit of earlier versions instead, which made the shipped FTB1 set "
                          "(stops at its evaluation budget; its last digits depend on the machine)")
    p.add_argument("--select", action="store_true",
                   help="choose further terms per coefficient before the fit (monomials in u, v, w beyond Eq. 20, by "
                        "held-out database error and the Cramér-Rao bound of the new gain, and drop the paper's "
                        "terms the database does not determine; selection.md, "
                        "model_terms.toml for vehicle.toml; a second Eq. 16 gain where one cannot follow the Mach "
                        "dependence); not with --plain")
    p.add_argument("--no-limits", action="store_true",
                   help="skip the report of where the model cannot follow the database (limits.md, "
                        "residual_map.png: the basis limit and Eq. 16's limit per coefficient; about as long as the fit)")
    add_out(p)
    p.set_defaults(func=cmd_identify_preflight, command="identify preflight")

    p = isub.add_parser("flight", help="postflight identification from flight data (two-step or output error)",
                        description=cmd_identify_flight.__doc__)
    p.add_argument("flight", type=Path, nargs="+", help="flight folder(s) (flight.csv) or CSV/Parquet file(s)")
    add_aircraft(p)
    p.add_argument("--method", choices=("two-step", "output-error"), default="two-step",
                   help="the paper's two-step UKF method (default) or output error on the replay")
    p.add_argument("--segment", action="append", metavar="START:END",
                   help="manoeuvre(s) to fit [s] (repeatable; default: each flight whole)")
    p.add_argument("--window", type=positive, default=None,
                   help="output error: restart the replay from the flight's state every WINDOW s (unstable vehicles)")
    p.add_argument("--estimate", default=None, metavar="NAME,...",
                   help="output error: the parameters to estimate (default: every free F0/Fsup the manoeuvres excite)")
    p.add_argument("--workers", type=count(1), default=None,
                   help="output error: processes for the sensitivities (default 2)")
    p.add_argument("--biases", default=None, metavar="auto|none|CHANNEL,...",
                   help="output error: channels whose constant output bias is estimated per manoeuvre (auto, the "
                        "default: the vanes, gyros and accelerometers, not the airspeed, whose level sets the dynamic "
                        "pressure; none for a flight aerosim check has corrected)")
    p.add_argument("--outputs", default=None, metavar="CHANNEL,...",
                   help="output error: the outputs fitted, e.g. alpha,q,theta,tas,ax,az,qdot (default: every one the "
                        "flight has, of --axes; a rate derivative is the measured one or the rate differentiated)")
    p.add_argument("--initial-state", choices=("estimate", "fixed"), default="estimate",
                   help="output error: estimate each window's initial state with the parameters (default), or take "
                        "the measured one as it is")
    p.add_argument("--input-lowpass", type=positive, default=None, metavar="HZ",
                   help="output error: zero-phase low-pass of the measured surfaces and thrust (default: none, "
                        "the inputs as measured)")
    p.add_argument("--axes", choices=("auto", "both", "longitudinal", "lateral"), default="auto",
                   help="output error: the axis whose parameters are estimated (auto: lateral too when the data "
                        "excite it); the axis not fitted is driven by its measured states")
    p.add_argument("--fly-other-axis", action="store_true",
                   help="output error, one-axis fit: fly the axis not fitted free on the model instead of driving "
                        "it by its measured states")
    p.add_argument("--max-relative-bound", type=positive, default=0.2,
                   help="largest corrected Cramér-Rao bound / |prior value| of an identifiable parameter")
    p.add_argument("--max-correlation", type=positive, default=0.9, help="largest |correlation| kept")
    p.add_argument("--hold-unidentified", action="store_true",
                   help="keep the excited but not identifiable parameters at their prior values, as the "
                        "paper does (default: their joint-fit values, which replay the flight better)")
    add_out(p)
    p.set_defaults(func=cmd_identify_flight, command="identify flight")

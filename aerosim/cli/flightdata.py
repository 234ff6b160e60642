"""Flight-data commands: ``aerosim import`` (a log through a channel map) and ``aerosim check``
(data compatibility by kinematic consistency)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .common import add_aircraft, add_out, aircraft_dir, finite, flight_file, resolve


def cmd_import(args) -> dict:
    """Import a flight log (CSV or Parquet) through a channel map (TOML): canonical channels in SI.

    The map names, for each canonical channel, the source column and its unit; time comes from a
    column or a fixed rate; ``[options] rate_hz`` resamples. Every problem is reported with the file,
    the column and the row range, and nothing is written unless the whole log passes.
    """
    import numpy as np

    from ..dataimport import ChannelMap, export, import_flight
    from ..vehicle import Vehicle

    cmap = ChannelMap.load(args.map)
    need: tuple[str, ...] = ()
    if args.for_job and args.aircraft is not None:
        from ..jobs import is_longitudinal, lateral_surfaces

        vehicle = Vehicle.load(args.aircraft)
        skip = lateral_surfaces(vehicle) if is_longitudinal(cmap.provides) else ()
        need += tuple(s.channel for s in vehicle.surfaces if s.channel not in skip)
        if vehicle.thrust is not None:
            need += ("thrust_n",)
    flight = import_flight(args.log, cmap, require=need, jobs=tuple(args.for_job or ()))
    name = f"flight.{args.format}"
    export(flight, args.out / name)
    t = flight.time_s
    dt = np.diff(t)
    repairs = flight.meta.get("repairs", [])
    for r in repairs:
        print(f"repaired {r['channel']} at t = {r['time_s']:.3f} s (row {r['first_row']}): "
              f"{r['samples']} smeared sample(s) replaced, {r['turns']:+d} turn(s)")
    for c, how in flight.meta.get("derived", {}).items():
        print(f"derived {c}: {how}")
    return {"command": "import", "log": str(args.log), "map": str(args.map), "rows": int(t.size),
            "start_s": float(t[0]), "end_s": float(t[-1]), "median_rate_hz": float(1.0 / np.median(dt)),
            "channels": [c for c in flight.frame.columns if c != "time_s"], "checked_for": list(args.for_job or ()),
            "derived": flight.meta.get("derived", {}), "repairs": repairs,
            "outputs": [name, "summary.json"]}


def cmd_check(args) -> dict:
    """Data compatibility check: IMU biases, air-data biases, scale factors and delay, and wind,
    from the flight's kinematic consistency; writes the corrected flight."""
    from ..fileio import atomic_write_text
    from ..flightdata import FlightData
    from ..ident.compatibility import ERRORS, check_compatibility
    from ..report import plot_compatibility, save_figure
    from ..vehicle import Vehicle

    aircraft, _ = resolve(args)
    vehicle = Vehicle.load(aircraft)
    path = Path(args.flight)
    flight = FlightData.read(flight_file(path))
    estimate = None
    if args.estimate:
        estimate = tuple(n.strip() for n in args.estimate.split(","))
    res = check_compatibility(flight, vehicle, args.start, args.end, estimate=estimate, wind=args.wind,
                              plausible=dict(args.plausible or ()))
    out = args.out
    table = res.table
    atomic_write_text(out / "table.csv", table.to_csv(index=False, float_format="%.6g"))

    def num(v, fmt):
        return "—" if v != v else format(v, fmt)

    md = [f"Data compatibility of {path}, {res.start_s:g}–{res.end_s:g} s.", ""]
    md += [f"* {a}" for a in res.assumed]
    md += ["", "| parameter | unit | estimate | σ conventional | σ corrected | applied | status |",
           "|---|---|---:|---:|---:|---|---|"]
    md += [f"| {r.parameter} | {r.unit} | {r.estimate:.5g} | {num(r.std_conventional, '.2g')} | "
           f"{num(r.std_corrected, '.2g')} | {'yes' if r.applied else 'no'} | {r.status} |"
           for r in table.itertuples()]
    atomic_write_text(out / "table.md", "\n".join(md) + "\n")
    corrected = res.corrected(flight)
    corrected.to_csv(out / "flight.csv")
    from ..fileio import atomic_write_json

    atomic_write_json(out / "flight.json", {"format": "aerosim.flight", "version": 1, "source": str(path),
                                            "corrected_by": "aerosim check",
                                            "compatibility": corrected.meta["compatibility"]})
    save_figure(plot_compatibility(res), out / "compatibility.png")
    for a in res.assumed:
        print(f"assumed: {a}")
    for r in table[~table.status.isin(["estimated"])].itertuples():
        if r.parameter in ERRORS:
            print(f"{r.parameter}: {r.status} (not applied)")
    errors = table[table.parameter.isin(list(ERRORS))]
    return {"command": "check", "flight": str(path), "start_s": res.start_s, "end_s": res.end_s,
            "seconds": round(res.seconds, 2), "iterations": res.iterations, "assumed": res.assumed,
            "estimates": {r.parameter: {"unit": r.unit, "estimate": float(r.estimate),
                                        "std_conventional": float(r.std_conventional),
                                        "std_corrected": float(r.std_corrected), "applied": bool(r.applied),
                                        "status": r.status} for r in errors.itertuples()},
            "not_applied": [r.parameter for r in errors.itertuples() if not r.applied],
            "residual_rms": res.residual_rms,
            "outputs": ["flight.csv (corrected)", "flight.json", "table.csv", "table.md", "compatibility.png",
                        "summary.json"]}


def _wind(text: str) -> tuple[float, float]:
    import math

    parts = text.split(",")
    try:
        n, e = (float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give the wind as NORTH,EAST in m/s (e.g. 3.5,-1.2)") from None
    if not (math.isfinite(n) and math.isfinite(e)):
        raise argparse.ArgumentTypeError(f"{text!r}: the wind must be finite")
    return n, e


def _plausible(text: str) -> tuple[str, tuple[float, float]]:
    import math

    from ..errors import did_you_mean
    from ..ident.compatibility import ERRORS

    name, _, rng = text.partition("=")
    lo, _, hi = rng.partition(":")
    if name not in ERRORS:
        raise argparse.ArgumentTypeError(f"{text!r}: unknown parameter {name!r}{did_you_mean(name, ERRORS)}")
    try:
        a, b = float(lo), float(hi)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give NAME=LOW:HIGH (e.g. k_tas=-0.05:0.05)") from None
    if not (math.isfinite(a) and math.isfinite(b) and a < b):
        raise argparse.ArgumentTypeError(f"{text!r}: LOW must be below HIGH, both finite")
    return name, (a, b)


def register(sub) -> None:
    p = sub.add_parser("import", help="import a flight log (CSV/Parquet) through a channel map", description=cmd_import.__doc__)
    p.add_argument("log", type=Path, help="the log: .csv, or .parquet/.pq")
    p.add_argument("--map", type=Path, required=True, help="channel map (TOML): source column and unit of each channel")
    p.add_argument("--for", dest="for_job", action="append", choices=("replay", "identify", "check", "output-error"),
                   help="check that the channels this job needs are present, mapped or derived (repeatable; "
                        "a record with no lateral channel is longitudinal and needs none; with --aircraft, "
                        "also the vehicle's surfaces and thrust)")
    p.add_argument("--aircraft", type=aircraft_dir, default=None, help="vehicle folder, for --for")
    p.add_argument("--format", choices=("csv", "parquet"), default="csv", help="output format (default csv)")
    add_out(p, "output folder (flight.csv or flight.parquet, summary.json)")
    p.set_defaults(func=cmd_import, command="import")

    p = sub.add_parser("check", help="data compatibility: sensor biases, scale factors, delays from the kinematics",
                       description=cmd_check.__doc__)
    p.add_argument("flight", type=Path, help="flight folder (flight.csv) or CSV/Parquet file")
    add_aircraft(p, params=False)
    p.add_argument("--start", type=finite, default=None, help="start of the stretch checked [s] (default: flight start)")
    p.add_argument("--end", type=finite, default=None, help="end [s] (default: flight end)")
    p.add_argument("--estimate", default=None, metavar="NAME,...",
                   help="error parameters to estimate (default all: b_p,b_q,b_r,b_ax,b_ay,b_az,b_alpha,k_alpha,"
                        "b_beta,k_beta,b_tas,k_tas,tau_air,w_n,w_e; what the flight cannot show is held and "
                        "said so)")
    p.add_argument("--wind", type=_wind, default=None, metavar="NORTH,EAST",
                   help="a known constant wind [m/s], held instead of estimated (without GPS velocities the "
                        "wind is unobservable and held at zero unless given)")
    p.add_argument("--plausible", type=_plausible, action="append", metavar="NAME=LOW:HIGH",
                   help="plausible range of an error parameter (SI; repeatable): an estimate outside it is "
                        "reported as implausible and not applied (defaults: aerosim.ident.compatibility.PLAUSIBLE)")
    add_out(p, "output folder (corrected flight.csv, table, figure)")
    p.set_defaults(func=cmd_check, command="check")

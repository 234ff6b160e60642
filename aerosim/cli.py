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
    return parser


def _version() -> str:
    from . import __version__

    return __version__


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 success, 2 bad input)."""
    from .fileio import atomic_write_json

    parser = build_parser()
    args = parser.parse_args(argv)
    start = time.perf_counter()
    try:
        summary = args.func(args)
        summary["wall_time_s"] = round(time.perf_counter() - start, 3)
        atomic_write_json(Path(args.out) / "summary.json", summary)
    except AerosimError as exc:
        print(f"aerosim {args.command}: error: {exc}", file=sys.stderr)
        return 2
    print(f"aerosim {args.command}: wrote {args.out}/ ({summary['wall_time_s']:.2f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

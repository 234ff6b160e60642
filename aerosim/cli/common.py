"""What the command groups share: argument types, the vehicle and flight arguments, summary cells."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..errors import AerosimError


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``aerosim model: error: ...``) and exit code 2."""

    def error(self, message: str):  # noqa: D401 - argparse's hook
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def aircraft_dir(value: str) -> Path:
    path = Path(value)
    if not (path / "vehicle.toml").is_file():
        raise argparse.ArgumentTypeError(f"{value}: not a vehicle folder (no vehicle.toml in it)")
    return path


def _number(value: str) -> float:
    try:
        return float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r} is not a number") from None


def positive(value: str) -> float:
    """A finite number > 0."""
    x = _number(value)
    if not (x > 0 and math.isfinite(x)):
        raise argparse.ArgumentTypeError(f"{value!r} must be a finite number > 0")
    return x


def finite(value: str) -> float:
    """A finite number (a time, a Mach number)."""
    x = _number(value)
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"{value!r} must be a finite number")
    return x


def count(minimum: int):
    """An integer >= ``minimum`` (a number of points, draws, workers)."""
    def parse(value: str) -> int:
        try:
            n = int(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{value!r} is not a whole number") from None
        if n < minimum:
            raise argparse.ArgumentTypeError(f"{value!r} must be at least {minimum}")
        return n
    parse.__name__ = f"integer >= {minimum}"
    return parse


def add_out(p: argparse.ArgumentParser, help: str = "output folder", required: bool = True,
            default: Path | None = None) -> None:
    """``--out`` (written whole when the command finishes, see :mod:`aerosim.cli.staging`) and ``--force``."""
    p.add_argument("--out", type=Path, required=required and default is None, default=default, help=help)
    p.add_argument("--force", action="store_true",
                   help="replace --out even if it holds files aerosim did not write")


def add_aircraft(p: argparse.ArgumentParser, params: bool = True) -> None:
    p.add_argument("--aircraft", type=aircraft_dir, default=None,
                   help="vehicle folder holding vehicle.toml and params/ (default: the shipped FTB1)")
    if params:
        p.add_argument("--params", type=Path, default=None,
                       help="parameter-set JSON (default: <aircraft>/params/preflight.json)")


def default_aircraft() -> Path:
    return Path(__file__).resolve().parents[2] / "aircraft" / "ftb1"


def resolve(args) -> tuple[Path, Path | None]:
    """The vehicle folder and the parameter file of ``args`` (their defaults filled in)."""
    aircraft = args.aircraft or default_aircraft()
    params = getattr(args, "params", None)
    if params is None and hasattr(args, "params"):
        params = aircraft / "params" / "preflight.json"
    return aircraft, params


def flight_file(path: Path) -> Path:
    """A flight folder's flight.csv (or flight.parquet), or the file itself."""
    if path.is_dir():
        for name in ("flight.csv", "flight.parquet"):
            if (path / name).is_file():
                return path / name
        return path / "flight.csv"
    return path


def read_flight(path: Path, job: str, vehicle=None):
    """The flight of a folder or file, with what ``job`` takes as given filled in
    (:func:`aerosim.jobs.prepare`: a longitudinal record's lateral channels, an absent heading),
    each assumption printed."""
    from ..flightdata import FlightData
    from ..jobs import prepare

    flight, notes = prepare(FlightData.read(flight_file(Path(path))), job, vehicle)
    for n in notes:
        print(f"{path}: {n}")
    return flight


def flight_segment(args, job: str = "replay", vehicle=None):
    """The flight of ``args.flight`` (folder or CSV) prepared for ``job``, its ``--start``/``--end``
    (default: all of it) and the ``--reconstruction`` frame (or None)."""
    from ..flightdata import FlightData

    path = Path(args.flight)
    flight = read_flight(path, job, vehicle)
    t = flight.time_s
    start = args.start if args.start is not None else float(t[0])
    end = args.end if args.end is not None else float(t[-1])
    recon = FlightData.read_csv(args.reconstruction).frame if args.reconstruction is not None else None
    return path, flight, start, end, recon


def json_number(v):
    """A table cell for summary.json: floats as floats, a non-finite bound as null."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) and not hasattr(v, "dtype"):
        return v
    x = float(v)
    return x if math.isfinite(x) else None


__all__ = ["Parser", "AerosimError", "aircraft_dir", "positive", "finite", "count", "add_out", "add_aircraft",
           "resolve", "flight_file", "flight_segment", "json_number", "default_aircraft"]

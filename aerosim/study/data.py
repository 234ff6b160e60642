"""The study's data source: the synthetic world, the only study module that imports ``aerosim.world``.

It makes what a flight-test campaign would hand over — the preflight database and measured flights —
and, apart, the truth the report's Table 1 compares against. The analysis stages of
:mod:`.pipeline` receive the measured :class:`~aerosim.flightdata.FlightData` only.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..adb import AeroDatabase
from ..errors import AerosimError
from ..flightdata import FlightData
from ..params import ParameterSet
from ..vehicle import Vehicle


@dataclass
class SyntheticFlight:
    """A flight as a test gives it (``measured``) and the truth it was flown with (for the report only)."""

    measured: FlightData
    truth: ParameterSet


def check_effects(specs) -> None:
    """Refuse unknown effect specs before any stage runs."""
    from ..world.effects import EffectSet

    EffectSet.from_specs(specs)


def database(vehicle: Vehicle, adb_dir: Path) -> AeroDatabase:
    """``adb_dir`` when it holds a database, else the synthetic stand-in for the vehicle."""
    if (Path(adb_dir) / "adb.csv").is_file():
        return AeroDatabase.load(adb_dir)
    from ..world.adb_standin import build_database

    return build_database(vehicle)


def fly(scenario: str, effects, seed: int, aircraft: Path, duration_s: float | None) -> SyntheticFlight:
    from ..world import fly as world_fly

    if not (Path(aircraft) / "params" / "preflight.json").is_file():
        raise AerosimError(f"{aircraft}: the synthetic flights need params/preflight.json (the world's truth is "
                           "made from it)")
    flight = world_fly(scenario, effects, seed=seed, aircraft_dir=aircraft, duration_s=duration_s)
    return SyntheticFlight(flight.measured, ParameterSet.from_dict(flight.truth["parameters"], "synthetic world truth"))

"""Flight data: time series with canonical, unit-suffixed channel names (DESIGN.md, *Units*).

:class:`FlightData` wraps a pandas DataFrame whose ``time_s`` column is strictly increasing and
whose other columns are channels of :data:`CHANNELS` (or surface positions ``<surface>_rad``).
Simulations, synthetic flights and imported flight logs all arrive as one.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .errors import AerosimError
from .fileio import atomic_write_text

#: Canonical channels: name -> (unit, description). Body axes x fwd, y right, z down.
CHANNELS: dict[str, tuple[str, str]] = {
    "time_s": ("s", "time"),
    "h_m": ("m", "altitude above sea level"),
    "h_agl_m": ("m", "height above ground"),
    "h_gps_m": ("m", "GPS altitude"),
    "lat_rad": ("rad", "geodetic latitude"),
    "lon_rad": ("rad", "longitude"),
    "tas_m_s": ("m/s", "true airspeed"),
    "mach": ("-", "Mach number"),
    "qbar_pa": ("Pa", "dynamic pressure"),
    "alpha_rad": ("rad", "angle of attack"),
    "beta_rad": ("rad", "sideslip angle"),
    "alphadot_rad_s": ("rad/s", "rate of change of alpha"),
    "betadot_rad_s": ("rad/s", "rate of change of beta"),
    "p_rad_s": ("rad/s", "body roll rate"),
    "q_rad_s": ("rad/s", "body pitch rate"),
    "r_rad_s": ("rad/s", "body yaw rate"),
    "phi_rad": ("rad", "bank angle"),
    "theta_rad": ("rad", "pitch angle"),
    "psi_rad": ("rad", "heading"),
    "pdot_rad_s2": ("rad/s^2", "body roll acceleration"),
    "qdot_rad_s2": ("rad/s^2", "body pitch acceleration"),
    "rdot_rad_s2": ("rad/s^2", "body yaw acceleration"),
    "p_static_pa": ("Pa", "static pressure"),
    "vn_m_s": ("m/s", "north ground speed"),
    "ve_m_s": ("m/s", "east ground speed"),
    "vd_m_s": ("m/s", "down ground speed"),
    "ax_m_s2": ("m/s^2", "specific force along body x at the CG (what an accelerometer reads)"),
    "ay_m_s2": ("m/s^2", "specific force along body y at the CG"),
    "az_m_s2": ("m/s^2", "specific force along body z at the CG"),
    "de_rad": ("rad", "elevator pseudo-control (symmetric elevon)"),
    "da_rad": ("rad", "aileron pseudo-control (differential elevon)"),
    "dr_rad": ("rad", "rudder pseudo-control"),
    "thrust_n": ("N", "measured thrust along the vehicle's thrust line (vehicle.toml [propulsion])"),
    "CD": ("-", "drag coefficient (wind axes, Eq. 9)"),
    "CS": ("-", "side-force coefficient (wind axes, Eq. 9: positive left)"),
    "CL": ("-", "lift coefficient (wind axes)"),
    "Cl": ("-", "rolling-moment coefficient (body axes, about the MRP)"),
    "Cm": ("-", "pitching-moment coefficient"),
    "Cn": ("-", "yawing-moment coefficient"),
}

#: Initial-condition channels, in the order JSBSim needs them set (../shared/notes/jsbsim.md).
IC_ORDER: tuple[str, ...] = ("lat_rad", "lon_rad", "h_m", "mach", "tas_m_s", "alpha_rad", "beta_rad",
                             "phi_rad", "theta_rad", "psi_rad", "p_rad_s", "q_rad_s", "r_rad_s")


@dataclass
class FlightData:
    """A validated time series of canonical channels.

    Attributes
    ----------
    frame : DataFrame — a ``time_s`` column and one column per channel, SI units
    meta : dict — free-form provenance (source, coupling, vehicle, ...)
    """

    frame: pd.DataFrame
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        self.validate(self.meta.get("source", "flight data"))

    def validate(self, source: str = "flight data") -> None:
        f = self.frame
        if "time_s" not in f.columns:
            raise AerosimError(f"{source}: no 'time_s' column")
        t = f["time_s"].to_numpy(float)
        if not np.all(np.isfinite(t)):
            raise AerosimError(f"{source}: 'time_s' not finite at row {int(np.flatnonzero(~np.isfinite(t))[0])}")
        bad = np.flatnonzero(np.diff(t) <= 0)
        if bad.size:
            raise AerosimError(f"{source}: 'time_s' not strictly increasing at rows {bad[0]}-{bad[0] + 1}")

    @property
    def time_s(self) -> np.ndarray:
        return self.frame["time_s"].to_numpy(float)

    def __getitem__(self, channel: str) -> np.ndarray:
        if channel not in self.frame.columns:
            raise AerosimError(f"channel {channel!r} not in the flight data; channels are "
                               f"{', '.join(self.frame.columns)}")
        return self.frame[channel].to_numpy(float)

    def require(self, channels, job: str) -> None:
        """Raise naming the ``channels`` that ``job`` needs and this flight lacks."""
        missing = [c for c in channels if c not in self.frame.columns]
        if missing:
            raise AerosimError(f"{self.meta.get('source', 'flight data')}: {job} needs channel(s) {', '.join(missing)}")

    def row(self, i: int = 0) -> dict[str, float]:
        return {k: float(v) for k, v in self.frame.iloc[i].items()}

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the channels as CSV (full precision), atomically."""
        return atomic_write_text(path, self.frame.to_csv(index=False, float_format="%.12g"))

    @classmethod
    def read(cls, path: str | os.PathLike) -> "FlightData":
        """Read canonical channels from a CSV or Parquet file (by extension) with a ``time_s`` column.

        Errors name the file, the column and the row; an angle or rate column whose unit the
        kinematics contradict (degrees in a ``_rad`` column) is refused
        (:func:`aerosim.unitcheck.check_kinematic_units`). A log in other columns or units goes
        through :func:`aerosim.dataimport.import_flight` first.
        """
        from .dataimport import read_table

        path = Path(path)
        frame = read_table(path)
        if len(frame) < 2:
            raise AerosimError(f"{path}: {'no data rows' if frame.empty else 'one data row'} under the header "
                               "(a flight needs at least two samples)")
        for col in frame.columns:
            if not pd.api.types.is_numeric_dtype(frame[col]):
                bad = pd.to_numeric(frame[col], errors="coerce").isna() & frame[col].notna()
                row = int(np.flatnonzero(bad.to_numpy())[0]) if bad.any() else 0
                raise AerosimError(f"{path}: column {col!r} is not numeric (row {row + 2} of the file: "
                                   f"{frame[col].iloc[row]!r})")
        if "time_s" not in frame.columns:
            raise AerosimError(f"{path}: no 'time_s' column (columns: {', '.join(map(str, frame.columns))})")
        frame = frame.astype(float)
        values = frame.to_numpy()
        bad = ~np.isfinite(values)
        if bad.any():
            row, col = (int(k) for k in np.argwhere(bad)[0])
            what = "empty or NaN" if np.isnan(values[row, col]) else f"{values[row, col]:+g}"
            more = int(bad.sum()) - 1
            raise AerosimError(f"{path}: column {frame.columns[col]!r} is {what} at row {row + 2} of the file"
                               f"{f' ({more} more non-finite cells)' if more else ''}; a flight's channels must "
                               "be finite (aerosim import bridges short gaps: options.max_gap_s)")
        from .unitcheck import check_kinematic_units

        check_kinematic_units(frame, str(path))
        return cls(frame, {"source": str(path)})

    read_csv = read


def read_initial_conditions(path: str | os.PathLike) -> dict[str, float]:
    """Initial conditions from a TOML or JSON file of canonical channels (``h_m = 15000.0`` ...)."""
    import json
    import tomllib

    path = Path(path)
    if not path.is_file():
        raise AerosimError(f"{path}: file not found")
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(path.read_text(encoding="utf-8"))
        else:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (ValueError, tomllib.TOMLDecodeError) as exc:
        raise AerosimError(f"{path}: cannot parse ({exc})") from None
    if not isinstance(data, dict):
        raise AerosimError(f"{path}: expected a table of channel = value")
    out = {}
    for k, v in data.items():
        if k not in IC_ORDER:
            from .errors import did_you_mean

            raise AerosimError(f"{path}: {k!r} is not an initial-condition channel{did_you_mean(k, IC_ORDER)}; "
                               f"expected any of "
                               f"{', '.join(IC_ORDER)}")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
            raise AerosimError(f"{path}: {k} must be a finite number, got {v!r}")
        out[k] = float(v)
    return out

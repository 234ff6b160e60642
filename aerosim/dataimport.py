"""Import of a flight log in its own columns and units: a channel map, validation, resampling, export.

A flight-test data system writes its own column names and units (``AOA`` in degrees, ``NZ`` in g,
``ALT`` in feet, ``PS`` in hPa ...). A **channel map** (TOML) says, for each canonical channel of
:data:`aerosim.flightdata.CHANNELS` (or a surface position ``<surface>_rad``), which source column
holds it and in what unit::

    [time]
    column = "Time"          # or: rate_hz = 50.0   (a fixed rate, time from the row number)
    unit = "s"

    [channels]
    alpha_rad = { column = "AOA", unit = "deg" }
    az_m_s2   = { column = "NZ",  unit = "g", scale = -1.0 }   # load factor up = -a_z
    h_m       = { column = "ALT", unit = "ft" }

    [options]
    rate_hz = 100.0          # resample every channel to this rate (default: keep the time column)
    max_gap_s = 0.2          # longest run of missing samples bridged by interpolation

Unit strings are read by `pint <https://pint.readthedocs.io>`_ with the flight-test spellings
added (``g`` is the standard gravity, not the gram; ``kt``, ``kts``, ``psf``, ``fps``). The
canonical unit comes from the channel name's suffix (``_rad``, ``_rad_s``, ``_m``, ``_m_s``,
``_m_s2``, ``_pa``, ``_n``; no suffix: dimensionless).

Every problem raises an :class:`~aerosim.errors.AerosimError` naming the file, the column and the
row range: a map naming an absent column, time stamps that repeat or go back, a run of missing
samples longer than ``max_gap_s``, a channel whose range betrays the wrong unit (a "rad" column
holding degrees), the channels a job needs and the map does not give. Nothing is written until
the whole log has passed; output goes through a temporary file and a rename.
"""

from __future__ import annotations

import io
import os
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pandas as pd

from .errors import AerosimError, did_you_mean
from .fileio import atomic_write_bytes
from .flightdata import CHANNELS, FlightData

#: Channel-name suffix -> canonical (SI) unit, longest suffix first.
_SUFFIX_UNITS = (("_rad_s2", "rad/s**2"), ("_rad_s", "rad/s"), ("_m_s2", "m/s**2"), ("_m_s", "m/s"),
                 ("_rad", "rad"), ("_pa", "Pa"), ("_n", "N"), ("_m", "m"), ("_s", "s"))

#: Flight-test unit spellings pint does not read the way a flight-test engineer means them.
_UNIT_ALIASES = {"g": "standard_gravity", "G": "standard_gravity", "g0": "standard_gravity",
                 "kt": "knot", "kts": "knot", "KTAS": "knot", "psf": "lbf/ft**2", "psi": "lbf/inch**2",
                 "fps": "ft/s", "deg/s2": "deg/s**2", "deg/s^2": "deg/s**2", "m/s2": "m/s**2",
                 "m/s^2": "m/s**2", "ft/s2": "ft/s**2", "ft/s^2": "ft/s**2", "-": "dimensionless",
                 "": "dimensionless", "1": "dimensionless"}

#: Physically possible range of a channel in SI units; outside it the unit is wrong.
#: (a value beyond it in the log is almost always a unit slip, e.g. degrees declared as radians)
PLAUSIBLE: dict[str, tuple[float, float]] = {
    "alpha_rad": (-np.pi, np.pi), "beta_rad": (-np.pi / 2, np.pi / 2),
    "phi_rad": (-1.01 * np.pi, 1.01 * np.pi), "theta_rad": (-np.pi / 2 - 0.01, np.pi / 2 + 0.01),
    "psi_rad": (-2.01 * np.pi, 2.01 * np.pi),
    "p_rad_s": (-10.0, 10.0), "q_rad_s": (-10.0, 10.0), "r_rad_s": (-10.0, 10.0),
    "ax_m_s2": (-200.0, 200.0), "ay_m_s2": (-200.0, 200.0), "az_m_s2": (-200.0, 200.0),
    "tas_m_s": (0.0, 3000.0), "mach": (0.0, 10.0), "h_m": (-1000.0, 100000.0),
    "p_static_pa": (1.0, 120000.0), "qbar_pa": (0.0, 500000.0),
    "de_rad": (-np.pi / 2, np.pi / 2), "da_rad": (-np.pi / 2, np.pi / 2), "dr_rad": (-np.pi / 2, np.pi / 2),
}
_SURFACE_RANGE = (-np.pi / 2, np.pi / 2)

#: Channels each job reads (beyond the surface positions of the vehicle).
JOB_CHANNELS: dict[str, tuple[str, ...]] = {
    "replay": ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad", "psi_rad",
               "h_m", "mach"),
    "identify": ("p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad",
                 "psi_rad", "alpha_rad", "beta_rad", "tas_m_s", "h_m", "mach"),
    "check": ("p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad",
              "psi_rad", "alpha_rad", "beta_rad", "tas_m_s", "h_m"),
}
JOB_CHANNELS["output-error"] = JOB_CHANNELS["replay"] + ("ax_m_s2", "ay_m_s2", "az_m_s2", "tas_m_s")


@lru_cache(maxsize=1)
def _registry():
    import pint

    return pint.UnitRegistry()


def canonical_unit(channel: str) -> str:
    """The SI unit of a canonical channel, from its name's suffix (``q_rad_s`` -> ``rad/s``)."""
    if channel == "time_s":
        return "s"
    for suffix, unit in _SUFFIX_UNITS:
        if channel.endswith(suffix):
            return unit
    return "dimensionless"


def unit_factor(unit: str, target: str, where: str) -> float:
    """Multiplier from ``unit`` to ``target``; the error names ``where`` (file and field)."""
    import pint

    ureg = _registry()
    try:
        q = ureg.Quantity(1.0, _UNIT_ALIASES.get(unit.strip(), unit.strip()))
        return float(q.to(_UNIT_ALIASES.get(target, target)).magnitude)
    except pint.errors.DimensionalityError:
        raise AerosimError(f"{where}: unit {unit!r} cannot be converted to {target!r}") from None
    except (pint.errors.UndefinedUnitError, AttributeError, TypeError, ValueError, AssertionError) as exc:
        raise AerosimError(f"{where}: unknown unit {unit!r} ({exc})") from None


def _is_target(channel: str) -> bool:
    return channel in CHANNELS or channel.endswith("_rad") or channel == "thrust_n"


@dataclass(frozen=True)
class ChannelSpec:
    """One mapped channel: source column, its unit, and an extra sign/scale and offset."""

    channel: str
    column: str
    unit: str
    factor: float          # unit conversion x scale: canonical = factor * raw + offset
    offset: float = 0.0


@dataclass(frozen=True)
class ChannelMap:
    """A parsed channel-map file (see the module docstring)."""

    channels: tuple[ChannelSpec, ...]
    time_column: str | None
    time_factor: float
    time_rate_hz: float | None
    rate_hz: float | None
    max_gap_s: float
    source: str = "<map>"

    @classmethod
    def load(cls, path: str | os.PathLike) -> "ChannelMap":
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except OSError as exc:
            raise AerosimError(f"{path}: cannot read channel map ({exc.strerror})") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise AerosimError(f"{path}: not valid TOML ({exc})") from None
        return cls.from_dict(data, str(path))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "<map>") -> "ChannelMap":
        unknown = set(data) - {"time", "channels", "options"}
        if unknown:
            raise AerosimError(f"{source}: unknown table(s) {', '.join(sorted(unknown))}"
                               f"{did_you_mean(sorted(unknown)[0], ('time', 'channels', 'options'))}; expected time, "
                               f"channels, options")
        time = data.get("time")
        if not isinstance(time, Mapping):
            raise AerosimError(f"{source}: table [time] missing: give column = \"...\" (and unit) or rate_hz")
        from .errors import check_keys

        check_keys(time, ("column", "unit", "rate_hz"), f"{source}: [time]")
        t_col, t_rate = time.get("column"), time.get("rate_hz")
        if (t_col is None) == (t_rate is None):
            raise AerosimError(f"{source}: [time] needs exactly one of column or rate_hz")
        if t_col is not None and (not isinstance(t_col, str) or not t_col):
            raise AerosimError(f"{source}: time.column must be a column name")
        if t_rate is not None:
            t_rate = _positive(t_rate, f"{source}: time.rate_hz")
        t_factor = unit_factor(str(time.get("unit", "s")), "s", f"{source}: time.unit")
        chans = data.get("channels")
        if not isinstance(chans, Mapping) or not chans:
            raise AerosimError(f"{source}: table [channels] missing or empty")
        specs = []
        for name, spec in chans.items():
            where = f"{source}: channels.{name}"
            if name == "time_s":
                raise AerosimError(f"{where}: time is given in the [time] table")
            if not _is_target(name):
                raise AerosimError(f"{where}: not a canonical channel (see aerosim.flightdata.CHANNELS, or "
                                   f"<surface>_rad for a surface position, thrust_n for a measured thrust)")
            if isinstance(spec, str):
                spec = {"column": spec}
            if not isinstance(spec, Mapping) or not isinstance(spec.get("column"), str):
                raise AerosimError(f"{where}: expected {{ column = \"...\", unit = \"...\" }}")
            bad = set(spec) - {"column", "unit", "scale", "offset"}
            if bad:
                raise AerosimError(f"{where}: unknown key(s) {', '.join(sorted(bad))}"
                                   f"{did_you_mean(sorted(bad)[0], ('column', 'unit', 'scale', 'offset'))}")
            target = canonical_unit(name)
            unit = str(spec.get("unit", "1" if target == "dimensionless" else ""))
            if not unit and target != "dimensionless":
                raise AerosimError(f"{where}: unit missing (the channel is in {target})")
            scale = _number(spec.get("scale", 1.0), f"{where}.scale")
            offset = _number(spec.get("offset", 0.0), f"{where}.offset")
            specs.append(ChannelSpec(name, spec["column"], unit,
                                     unit_factor(unit, target, f"{where}.unit") * scale, offset))
        opts = data.get("options", {})
        if not isinstance(opts, Mapping):
            raise AerosimError(f"{source}: [options] must be a table")
        bad = set(opts) - {"rate_hz", "max_gap_s"}
        if bad:
            raise AerosimError(f"{source}: options: unknown key(s) {', '.join(sorted(bad))}"
                               f"{did_you_mean(sorted(bad)[0], ('rate_hz', 'max_gap_s'))}")
        rate = _positive(opts["rate_hz"], f"{source}: options.rate_hz") if "rate_hz" in opts else None
        gap = _number(opts.get("max_gap_s", 0.2), f"{source}: options.max_gap_s")
        if gap < 0:
            raise AerosimError(f"{source}: options.max_gap_s must be >= 0")
        return cls(tuple(specs), t_col, t_factor, t_rate, rate, gap, source)


def _number(v, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise AerosimError(f"{where} must be a finite number, got {v!r}")
    return float(v)


def _positive(v, where: str) -> float:
    v = _number(v, where)
    if v <= 0:
        raise AerosimError(f"{where} must be > 0, got {v!r}")
    return v


def _rows(i: int, j: int | None = None) -> str:
    """File row numbers (1 = header) of data rows i..j (0-based)."""
    return f"row {i + 2}" if j is None or j == i else f"rows {i + 2}-{j + 2}"


def read_table(path: str | os.PathLike) -> pd.DataFrame:
    """A CSV or Parquet log as a DataFrame (by extension; ``.parquet``/``.pq`` are Parquet)."""
    path = Path(path)
    if not path.is_file():
        raise AerosimError(f"{path}: file not found")
    if path.suffix.lower() in (".parquet", ".pq"):
        try:
            return pd.read_parquet(path)
        except Exception as exc:  # pyarrow raises its own ArrowInvalid / OSError
            raise AerosimError(f"{path}: not a readable Parquet file ({exc})") from None
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise AerosimError(f"{path}: cannot read ({exc.strerror})") from None
    _check_fields(raw, path)
    try:
        return pd.read_csv(io.BytesIO(raw))
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise AerosimError(f"{path}: not a readable CSV file ({' '.join(str(exc).split())})") from None


def _check_fields(raw: bytes, path: Path) -> None:
    """Refuse a CSV row with fewer or more cells than the header (a truncated or damaged row).

    pandas would fill the missing cells of a row cut short with NaN, and a last cell cut inside
    its number (``0.`` for ``0.8123``) cannot be told from a real value: the row is refused, named
    by its line number. Files with quoted cells are left to the CSV parser.
    """
    if b'"' in raw:
        return
    lines = raw.split(b"\n")
    if lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        return
    width = lines[0].count(b",") + 1
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        cells = line.count(b",") + 1
        if cells != width:
            last = i == len(lines)
            why = " (the file ends inside it: truncated)" if last and not raw.endswith(b"\n") else ""
            raise AerosimError(f"{path}: row {i} has {cells} cells where the header has {width}{why}; "
                               "repair or remove the row")
    if not raw.endswith(b"\n") and len(lines) > 1 and lines[-1].rstrip(b"\r").endswith((b".", b",", b"-", b"e", b"E")):
        raise AerosimError(f"{path}: row {len(lines)}, the last, ends inside a number "
                           f"({lines[-1][-12:].decode('ascii', 'replace')!r}, no line end): truncated; "
                           "repair or remove the row")


def _numeric(raw: pd.Series, path, column: str) -> np.ndarray:
    values = pd.to_numeric(raw, errors="coerce")
    bad = values.isna() & raw.notna() & (raw.astype(str).str.strip() != "")
    if bad.any():
        i = np.flatnonzero(bad.to_numpy())
        raise AerosimError(f"{path}: column {column!r} is not numeric at {_rows(int(i[0]))} "
                           f"({raw.iloc[int(i[0])]!r}){f' and {i.size - 1} more rows' if i.size > 1 else ''}")
    return values.to_numpy(float)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of every run of True in ``mask``."""
    if not mask.any():
        return []
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))


def import_flight(path: str | os.PathLike, cmap: ChannelMap, require: tuple[str, ...] = ()) -> FlightData:
    """Read ``path`` through ``cmap``: canonical channels in SI, validated, resampled if asked.

    ``require`` lists channels the caller's job needs; their absence is an error naming them.
    """
    path = Path(path)
    raw = read_table(path)
    if raw.empty:
        raise AerosimError(f"{path}: no data rows")
    columns = [str(c) for c in raw.columns]
    raw.columns = columns
    absent = [(s.channel, s.column) for s in cmap.channels if s.column not in columns]
    if cmap.time_column is not None and cmap.time_column not in columns:
        absent.insert(0, ("time_s", cmap.time_column))
    if absent:
        raise AerosimError(f"{cmap.source}: column(s) not in {path}: "
                           + ", ".join(f"{col!r} (for {ch})" for ch, col in absent)
                           + f"; the file's columns are {', '.join(columns)}")
    missing = [c for c in require if c not in {s.channel for s in cmap.channels}]
    if missing:
        raise AerosimError(f"{cmap.source}: the job needs channel(s) {', '.join(missing)}, which the map "
                           f"does not give (file {path})")
    n = len(raw)
    if cmap.time_column is not None:
        t = _numeric(raw[cmap.time_column], path, cmap.time_column) * cmap.time_factor
        nan = np.flatnonzero(~np.isfinite(t))
        if nan.size:
            raise AerosimError(f"{path}: time column {cmap.time_column!r} is missing at {_rows(int(nan[0]))}"
                               f"{f' and {nan.size - 1} more rows' if nan.size > 1 else ''}")
        dt = np.diff(t)
        if (back := np.flatnonzero(dt < 0)).size:
            i = int(back[0])
            raise AerosimError(f"{path}: time column {cmap.time_column!r} goes back at {_rows(i, i + 1)} "
                               f"({t[i]:.6g} s then {t[i + 1]:.6g} s){_more(back)}")
        if (dup := np.flatnonzero(dt == 0)).size:
            i = int(dup[0])
            raise AerosimError(f"{path}: time column {cmap.time_column!r} repeats {t[i]:.6g} s at "
                               f"{_rows(i, i + 1)}{_more(dup)}")
    else:
        t = np.arange(n) / cmap.time_rate_hz
    out: dict[str, np.ndarray] = {}
    for spec in cmap.channels:
        x = _numeric(raw[spec.column], path, spec.column) * spec.factor + spec.offset
        out[spec.channel] = _bridge(t, x, cmap.max_gap_s, path, spec.column)
        _check_range(spec, out[spec.channel], path)
    _check_accelerometers(cmap, out, path)
    frame = pd.DataFrame({"time_s": t, **out})
    if cmap.rate_hz is not None:
        frame = resample(frame, cmap.rate_hz)
    return FlightData(frame, {"source": str(path), "channel_map": cmap.source})


def _more(idx: np.ndarray) -> str:
    return f" and at {idx.size - 1} more place(s)" if idx.size > 1 else ""


def _bridge(t: np.ndarray, x: np.ndarray, max_gap_s: float, path, column: str) -> np.ndarray:
    """Fill runs of missing samples no longer than ``max_gap_s`` by linear interpolation."""
    bad = ~np.isfinite(x)
    if not bad.any():
        return x
    good = np.flatnonzero(~bad)
    if good.size < 2:
        raise AerosimError(f"{path}: column {column!r} has fewer than two valid samples")
    for a, b in _runs(bad):
        span = t[min(b + 1, t.size - 1)] - t[max(a - 1, 0)]
        if span > max_gap_s + 1e-12:
            raise AerosimError(f"{path}: column {column!r} is missing (NaN or empty) at {_rows(int(a), int(b))}, "
                               f"{b - a + 1} sample(s) over {span:.3g} s, longer than options.max_gap_s = "
                               f"{max_gap_s:g} s")
    return np.interp(t, t[good], x[good])


def _check_range(spec: ChannelSpec, x: np.ndarray, path) -> None:
    lo, hi = PLAUSIBLE.get(spec.channel, _SURFACE_RANGE if spec.channel.endswith("_rad") else (-np.inf, np.inf))
    out = (x < lo) | (x > hi)
    if not out.any():
        return
    a, b = _runs(out)[0]
    worst = float(x[out][np.argmax(np.abs(x[out]))])
    unit = canonical_unit(spec.channel)
    hint = ""
    if unit.startswith("rad") and spec.unit.strip() in ("rad", "rad/s", "rad/s**2"):
        hint = f"; is the unit deg{spec.unit.strip()[3:]}?"
    raise AerosimError(f"{path}: column {spec.column!r} (-> {spec.channel}, declared {spec.unit!r}) reaches "
                       f"{worst:.4g} {unit} at {_rows(int(a), int(b))}, outside the physical range "
                       f"[{lo:.4g}, {hi:.4g}] {unit}{hint}")


def _check_accelerometers(cmap: ChannelMap, out: dict[str, np.ndarray], path) -> None:
    """Specific force of a flying vehicle is about 1 g: a median near 1 m/s^2 means g read as m/s^2."""
    names = ("ax_m_s2", "ay_m_s2", "az_m_s2")
    if not all(c in out for c in names):
        return
    norm = np.sqrt(sum(out[c] ** 2 for c in names))
    med = float(np.median(norm))
    if med < 3.0:
        cols = ", ".join(repr(s.column) for s in cmap.channels if s.channel in names)
        raise AerosimError(f"{path}: columns {cols}: the specific force has a median magnitude of {med:.3g} m/s^2 "
                           f"over rows 2-{len(norm) + 1}, where a flying vehicle reads about 9.8; is the unit 'g'?")


def resample(frame: pd.DataFrame, rate_hz: float) -> pd.DataFrame:
    """Every channel linearly interpolated onto a uniform grid at ``rate_hz`` over the time span."""
    t = frame["time_s"].to_numpy(float)
    n = int(np.floor((t[-1] - t[0]) * rate_hz + 1e-9)) + 1
    grid = t[0] + np.arange(n) / rate_hz
    return pd.DataFrame({"time_s": grid, **{c: np.interp(grid, t, frame[c].to_numpy(float))
                                            for c in frame.columns if c != "time_s"}})


def export(flight: FlightData, path: str | os.PathLike) -> Path:
    """Write ``flight`` as CSV or Parquet (by extension), atomically."""
    path = Path(path)
    if path.suffix.lower() in (".parquet", ".pq"):
        buf = io.BytesIO()
        flight.frame.to_parquet(buf, index=False)
        return atomic_write_bytes(path, buf.getvalue())
    if path.suffix.lower() != ".csv":
        raise AerosimError(f"{path}: output must end in .csv or .parquet")
    return flight.to_csv(path)

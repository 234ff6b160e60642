"""Import of a flight log in its own columns and units: a channel map, validation, resampling, export.

A flight-test data system writes its own column names and units (``AOA`` in degrees, ``NZ`` in g,
``ALT`` in feet, ``PS`` in hPa ...). A **channel map** (TOML) says, for each canonical channel of
:data:`aerosim.flightdata.CHANNELS` (or a surface position ``<surface>_rad``, or ``<surface>_frac`` for a fraction of travel), which source column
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
    unwrap = ["psi_rad", "phi_rad"]   # angles unwrapped, a recorder's smeared wrap repaired (default)
    wrap_step_deg = 30.0     # a change between two samples faster than this is a wrap or a glitch

A channel may be an expression of columns (``thrust_n = { expr = "FN_L + FN_R", unit = "lbf" }``,
:mod:`aerosim.expressions`). What the record lacks but its other channels determine is derived
through the standard atmosphere (:mod:`aerosim.airdata`)::

    [derived]
    h_m = "static_pressure"                      # pressure altitude of p_static_pa
    mach = "tas"                                 # tas_m_s / speed of sound (ISA at h_m) ...
    # mach = { from = "tas", temperature = { column = "SAT", unit = "degC" } }
    # h_m = { from = "density", density_kg_m3 = 0.905 }   (a test condition, or column/unit)

The file itself: by default a CSV with a header (or Parquet, by extension). A ``[file]`` table
reads what other data systems write::

    [file]
    format = "whitespace"    # csv (delimiter = ";" ...), whitespace, fixed (widths = [...]), parquet
    header = false           # no header row: the names come from columns
    columns = ["T", "AOA", "Q", ...]
    skip_rows = 3            # a preamble before the header or the data
    comment = "#"

Unit strings are read by `pint <https://pint.readthedocs.io>`_ with the flight-test spellings
added (``g`` is the standard gravity, not the gram; ``kt``, ``kts``, ``psf``, ``fps``). The
canonical unit comes from the channel name's suffix (``_rad``, ``_rad_s``, ``_m``, ``_m_s``,
``_m_s2``, ``_pa``, ``_n``; no suffix: dimensionless).

Every problem raises an :class:`~aerosim.errors.AerosimError` naming the file, the column and the
row range: a map naming an absent column, time stamps that repeat or go back, a run of missing
samples longer than ``max_gap_s``, a channel whose range betrays the wrong unit (a "rad" column
holding degrees), the channels a job needs and the map does not give (with the option that would
supply each, :mod:`aerosim.jobs`), a first row of numbers taken for a header. Nothing is written until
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

from . import airdata
from .angles import repair_wraps
from .errors import AerosimError, check_keys, did_you_mean
from .expressions import Expression
from .fileio import atomic_write_bytes
from .flightdata import CHANNELS, FlightData

#: Channel-name suffix -> canonical (SI) unit, longest suffix first.
_SUFFIX_UNITS = (("_rad_s2", "rad/s**2"), ("_rad_s", "rad/s"), ("_m_s2", "m/s**2"), ("_m_s", "m/s"),
                 ("_rad", "rad"), ("_pa", "Pa"), ("_n", "N"), ("_m", "m"), ("_s", "s"), ("_frac", "dimensionless"))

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
_FRACTION_RANGE = (-0.05, 1.05)    # a position as a fraction of its travel (a gear, a speed brake)

FILE_FORMATS = ("auto", "csv", "whitespace", "fixed", "parquet")
ANGLE_CHANNELS = ("psi_rad", "phi_rad")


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
    return channel in CHANNELS or channel.endswith(("_rad", "_frac")) or channel == "thrust_n"


@dataclass(frozen=True)
class ChannelSpec:
    """One mapped channel: a source column (or an expression of columns), its unit, and an extra
    sign/scale and offset."""

    channel: str
    column: str            # the column, or the expression's text
    unit: str
    factor: float          # unit conversion x scale: canonical = factor * raw + offset
    offset: float = 0.0
    expression: Expression | None = None

    @property
    def columns(self) -> tuple[str, ...]:
        """The source columns this channel reads."""
        return self.expression.columns if self.expression is not None else (self.column,)


@dataclass(frozen=True)
class FileFormat:
    """How the log file is laid out (the map's ``[file]`` table)."""

    format: str = "auto"               # auto: Parquet by extension, else CSV
    delimiter: str = ","
    header: bool = True
    columns: tuple[str, ...] = ()
    widths: tuple[int, ...] = ()
    skip_rows: int = 0
    comment: str | None = None


@dataclass(frozen=True)
class DerivedSpec:
    """One derived channel (the map's ``[derived]`` table, :data:`aerosim.airdata.METHODS`)."""

    channel: str
    method: str
    reads: tuple[str, ...]                       # canonical channels it needs
    temperature: tuple[str, str] | None = None   # (column, unit) of a static temperature
    density: float | tuple[str, str] | None = None  # kg/m^3, or (column, unit)

    @property
    def columns(self) -> tuple[str, ...]:
        """The source columns it reads (a temperature's, a density's)."""
        return tuple(spec[0] for spec in (self.temperature, self.density) if isinstance(spec, tuple))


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
    file: FileFormat = FileFormat()
    derived: tuple[DerivedSpec, ...] = ()
    unwrap: tuple[str, ...] = ANGLE_CHANNELS
    wrap_step_rad: float = float(np.radians(30.0))

    @property
    def provides(self) -> tuple[str, ...]:
        """Every canonical channel the map gives, mapped or derived."""
        return tuple(s.channel for s in self.channels) + tuple(d.channel for d in self.derived)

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
        tables = ("time", "channels", "derived", "options", "file")
        unknown = set(data) - set(tables)
        if unknown:
            raise AerosimError(f"{source}: unknown table(s) {', '.join(sorted(unknown))}"
                               f"{did_you_mean(sorted(unknown)[0], tables)}; expected {', '.join(tables)}")
        time = data.get("time")
        if not isinstance(time, Mapping):
            raise AerosimError(f"{source}: table [time] missing: give column = \"...\" (and unit) or rate_hz")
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
        specs = [_channel_spec(name, spec, f"{source}: channels.{name}") for name, spec in chans.items()]
        derived_t = data.get("derived", {})
        if not isinstance(derived_t, Mapping):
            raise AerosimError(f"{source}: [derived] must be a table of channel = method")
        derived = [_derived_spec(name, spec, f"{source}: derived.{name}") for name, spec in derived_t.items()]
        both = sorted(set(s.channel for s in specs) & set(d.channel for d in derived))
        if both:
            raise AerosimError(f"{source}: {', '.join(both)} both mapped in [channels] and derived in [derived]; "
                               "keep one")
        opts = data.get("options", {})
        if not isinstance(opts, Mapping):
            raise AerosimError(f"{source}: [options] must be a table")
        check_keys(opts, ("rate_hz", "max_gap_s", "unwrap", "wrap_step_deg"), f"{source}: options")
        rate = _positive(opts["rate_hz"], f"{source}: options.rate_hz") if "rate_hz" in opts else None
        gap = _number(opts.get("max_gap_s", 0.2), f"{source}: options.max_gap_s")
        if gap < 0:
            raise AerosimError(f"{source}: options.max_gap_s must be >= 0")
        unwrap = opts.get("unwrap", list(ANGLE_CHANNELS))
        if not isinstance(unwrap, list) or not all(isinstance(u, str) and u.endswith("_rad") for u in unwrap):
            raise AerosimError(f"{source}: options.unwrap must be a list of angle channels (\"psi_rad\", ...)")
        step = _positive(opts.get("wrap_step_deg", 30.0), f"{source}: options.wrap_step_deg")
        return cls(tuple(specs), t_col, t_factor, t_rate, rate, gap, source,
                   _file_format(data.get("file", {}), f"{source}: [file]"), tuple(derived), tuple(unwrap),
                   float(np.radians(step)))


def _channel_spec(name: str, spec, where: str) -> ChannelSpec:
    if name == "time_s":
        raise AerosimError(f"{where}: time is given in the [time] table")
    if not _is_target(name):
        raise AerosimError(f"{where}: not a canonical channel (see aerosim.flightdata.CHANNELS, or "
                           f"<surface>_rad or <surface>_frac for a surface position, thrust_n for a measured thrust)"
                           f"{did_you_mean(name, CHANNELS)}")
    if isinstance(spec, str):
        spec = {"column": spec}
    if not isinstance(spec, Mapping) or (("column" in spec) == ("expr" in spec)):
        raise AerosimError(f"{where}: expected {{ column = \"...\", unit = \"...\" }} or "
                           f"{{ expr = \"A + B\", unit = \"...\" }} (exactly one of column and expr)")
    check_keys(spec, ("column", "expr", "unit", "scale", "offset"), where)
    source = spec.get("column", spec.get("expr"))
    if not isinstance(source, str) or not source.strip():
        raise AerosimError(f"{where}: {'column' if 'column' in spec else 'expr'} must be a non-empty string")
    expression = Expression(source, f"{where}.expr") if "expr" in spec else None
    target = canonical_unit(name)
    unit = str(spec.get("unit", "1" if target == "dimensionless" else ""))
    if not unit and target != "dimensionless":
        raise AerosimError(f"{where}: unit missing (the channel is in {target})")
    scale = _number(spec.get("scale", 1.0), f"{where}.scale")
    offset = _number(spec.get("offset", 0.0), f"{where}.offset")
    return ChannelSpec(name, source, unit, unit_factor(unit, target, f"{where}.unit") * scale, offset, expression)


def _column_unit(spec, where: str) -> tuple[str, str]:
    if not isinstance(spec, Mapping) or not isinstance(spec.get("column"), str) or not isinstance(
            spec.get("unit"), str):
        raise AerosimError(f"{where}: expected {{ column = \"...\", unit = \"...\" }}")
    check_keys(spec, ("column", "unit"), where)
    return spec["column"], spec["unit"]


def _derived_spec(name: str, spec, where: str) -> DerivedSpec:
    if name not in airdata.METHODS:
        raise AerosimError(f"{where}: {name} cannot be derived{did_you_mean(name, airdata.METHODS)}; derivable: "
                           f"{', '.join(airdata.METHODS)}")
    methods = airdata.METHODS[name]
    if isinstance(spec, str):
        spec = {"from": spec}
    if not isinstance(spec, Mapping) or not isinstance(spec.get("from"), str):
        raise AerosimError(f"{where}: expected a method name ({', '.join(methods)}) or {{ from = \"...\", ... }}")
    method = spec["from"]
    if method not in methods:
        raise AerosimError(f"{where}: unknown method {method!r}{did_you_mean(method, methods)}; {name} is derived "
                           "from " + "; ".join(f"{m!r}: {why}" for m, (_, why) in methods.items()))
    check_keys(spec, ("from", "temperature", "density_kg_m3", "density"), where)
    temperature = _column_unit(spec["temperature"], f"{where}.temperature") if "temperature" in spec else None
    if temperature is not None and method not in ("tas", "mach"):
        raise AerosimError(f"{where}: temperature is used only by mach = \"tas\" and tas_m_s = \"mach\"")
    density = None
    if method == "density":
        if ("density_kg_m3" in spec) == ("density" in spec):
            raise AerosimError(f"{where}: give the air density: density_kg_m3 = ... (a test condition) or "
                               "density = { column = \"...\", unit = \"kg/m^3\" }")
        density = (_positive(spec["density_kg_m3"], f"{where}.density_kg_m3") if "density_kg_m3" in spec
                   else _column_unit(spec["density"], f"{where}.density"))
    elif "density_kg_m3" in spec or "density" in spec:
        raise AerosimError(f"{where}: a density is used only by h_m = {{ from = \"density\" }}")
    reads = methods[method][0]
    if method in ("tas", "mach") and temperature is None:
        reads = reads + ("h_m",)
    return DerivedSpec(name, method, reads, temperature, density)


def _file_format(spec, where: str) -> FileFormat:
    if not isinstance(spec, Mapping):
        raise AerosimError(f"{where} must be a table")
    check_keys(spec, ("format", "delimiter", "header", "columns", "widths", "skip_rows", "comment"), where)
    fmt = spec.get("format", "auto")
    if fmt not in FILE_FORMATS:
        raise AerosimError(f"{where}: format {fmt!r} unknown{did_you_mean(str(fmt), FILE_FORMATS)}; formats are "
                           f"{', '.join(FILE_FORMATS)}")
    header = spec.get("header", True)
    if not isinstance(header, bool):
        raise AerosimError(f"{where}: header must be true or false")
    columns = spec.get("columns", [])
    if not isinstance(columns, list) or not all(isinstance(c, str) and c for c in columns):
        raise AerosimError(f"{where}: columns must be a list of column names")
    if len(set(columns)) != len(columns):
        dup = next(c for c in columns if columns.count(c) > 1)
        raise AerosimError(f"{where}: column {dup!r} named twice in columns")
    if not header and not columns and fmt != "parquet":
        raise AerosimError(f"{where}: header = false needs the names: columns = [\"...\", ...]")
    widths = spec.get("widths", [])
    if fmt == "fixed":
        if (not isinstance(widths, list) or not widths
                or not all(isinstance(w, int) and not isinstance(w, bool) and w > 0 for w in widths)):
            raise AerosimError(f"{where}: format = \"fixed\" needs widths = [positive integers], one per column")
        if columns and len(columns) != len(widths):
            raise AerosimError(f"{where}: {len(columns)} columns but {len(widths)} widths")
    elif widths:
        raise AerosimError(f"{where}: widths is used only with format = \"fixed\"")
    delimiter = spec.get("delimiter", ",")
    if not isinstance(delimiter, str) or len(delimiter) != 1 or delimiter in ' "\n':
        raise AerosimError(f"{where}: delimiter must be one character (for spaces use format = \"whitespace\")")
    skip = spec.get("skip_rows", 0)
    if isinstance(skip, bool) or not isinstance(skip, int) or skip < 0:
        raise AerosimError(f"{where}: skip_rows must be an integer >= 0")
    comment = spec.get("comment")
    if comment is not None and (not isinstance(comment, str) or len(comment) != 1):
        raise AerosimError(f"{where}: comment must be one character")
    return FileFormat(fmt, delimiter, header, tuple(columns), tuple(widths), skip, comment)


def _number(v, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise AerosimError(f"{where} must be a finite number, got {v!r}")
    return float(v)


def _positive(v, where: str) -> float:
    v = _number(v, where)
    if v <= 0:
        raise AerosimError(f"{where} must be > 0, got {v!r}")
    return v


def _rows(i: int, j: int | None = None, first: int = 2) -> str:
    """File row numbers of data rows i..j (0-based); ``first`` is the file row of data row 0."""
    return f"row {i + first}" if j is None or j == i else f"rows {i + first}-{j + first}"


def read_table(path: str | os.PathLike, fmt: FileFormat | None = None) -> pd.DataFrame:
    """A log as a DataFrame: CSV with a header or Parquet (by extension), or as ``fmt`` says.

    Every data row must have as many cells as the header (or ``fmt.columns``); a row cut short or
    a first row of numbers read as a header is refused, naming the row.
    """
    path = Path(path)
    fmt = fmt or FileFormat()
    if not path.is_file():
        raise AerosimError(f"{path}: file not found")
    if fmt.format == "parquet" or (fmt.format == "auto" and path.suffix.lower() in (".parquet", ".pq")):
        try:
            frame = pd.read_parquet(path)
        except Exception as exc:  # pyarrow raises its own ArrowInvalid / OSError
            raise AerosimError(f"{path}: not a readable Parquet file ({exc})") from None
        return _named(frame, fmt, path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise AerosimError(f"{path}: cannot read ({exc.strerror})") from None
    lines = raw.split(b"\n")
    body = b"\n".join(lines[fmt.skip_rows:])
    first_row = fmt.skip_rows + 1          # file row of the header, or of the first data row
    kind = "whitespace" if fmt.format == "whitespace" else "fixed" if fmt.format == "fixed" else "csv"
    if kind != "fixed":
        _check_fields(body, path, None if kind == "whitespace" else fmt.delimiter.encode(), fmt, first_row)
    names = list(fmt.columns) if (fmt.columns and not fmt.header) else None
    header = 0 if fmt.header else None
    try:
        if kind == "fixed":
            frame = pd.read_fwf(io.BytesIO(body), widths=list(fmt.widths), header=header, names=names,
                                comment=fmt.comment)
        else:
            frame = pd.read_csv(io.BytesIO(body), sep=r"\s+" if kind == "whitespace" else fmt.delimiter,
                                header=header, names=names, comment=fmt.comment)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise AerosimError(f"{path}: not a readable {kind} file ({' '.join(str(exc).split())})") from None
    if fmt.header:
        top = body.lstrip(b"\r\n").split(b"\n", 1)[0].decode("utf-8", "replace")
        heads = (top.split() if kind == "whitespace" else top.split(fmt.delimiter)) if kind != "fixed" else [
            str(c) for c in frame.columns]
        if heads and all(_is_number(h.strip()) for h in heads):
            raise AerosimError(f"{path}: the header (row {first_row}) is all numbers ({', '.join(heads[:4])}, ...): "
                               "the file has no header row; give [file] header = false and "
                               "columns = [\"...\", ...] in the channel map")
    return _named(frame, fmt, path)


def _named(frame: pd.DataFrame, fmt: FileFormat, path: Path) -> pd.DataFrame:
    if fmt.columns and fmt.header:
        if len(fmt.columns) != frame.shape[1]:
            raise AerosimError(f"{path}: {frame.shape[1]} columns in the file but {len(fmt.columns)} names in "
                               "[file] columns")
        frame.columns = list(fmt.columns)
    return frame


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _check_fields(raw: bytes, path: Path, delimiter: bytes | None = b",", fmt: FileFormat | None = None,
                  first_row: int = 1) -> None:
    """Refuse a row with fewer or more cells than the header (a truncated or damaged row).

    pandas would fill the missing cells of a row cut short with NaN, and a last cell cut inside
    its number (``0.`` for ``0.8123``) cannot be told from a real value: the row is refused, named
    by its line number. ``delimiter`` None: cells separated by whitespace. Files with quoted cells
    are left to the CSV parser.
    """
    if b'"' in raw:
        return
    lines = raw.split(b"\n")
    if lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        return
    comment = fmt.comment.encode() if fmt is not None and fmt.comment else None

    def cells(line: bytes) -> int:
        if comment is not None:
            line = line.split(comment, 1)[0]
        return len(line.split()) if delimiter is None else line.count(delimiter) + 1

    no_header = fmt is not None and not fmt.header
    if no_header:
        width, what, start = len(fmt.columns), "[file] columns names", 0
    else:
        width, what, start = cells(lines[0]), "the header has", 1
    for i, line in enumerate(lines[start:], start=start):
        if not line.strip() or (comment is not None and not line.split(comment, 1)[0].strip()):
            continue
        n = cells(line)
        if n != width:
            last = i == len(lines) - 1
            why = " (the file ends inside it: truncated)" if last and not raw.endswith(b"\n") else ""
            raise AerosimError(f"{path}: row {i + first_row} has {n} cells where {what} {width}{why}; "
                               "repair or remove the row")
    if (not raw.endswith(b"\n") and len(lines) > start
            and lines[-1].rstrip(b"\r").endswith((b".", b",", b"-", b"e", b"E"))):
        raise AerosimError(f"{path}: row {len(lines) - 1 + first_row}, the last, ends inside a number "
                           f"({lines[-1][-12:].decode('ascii', 'replace')!r}, no line end): truncated; "
                           "repair or remove the row")


def _numeric(raw: pd.Series, path, column: str, first: int = 2) -> np.ndarray:
    values = pd.to_numeric(raw, errors="coerce")
    bad = values.isna() & raw.notna() & (raw.astype(str).str.strip() != "")
    if bad.any():
        i = np.flatnonzero(bad.to_numpy())
        raise AerosimError(f"{path}: column {column!r} is not numeric at {_rows(int(i[0]), first=first)} "
                           f"({raw.iloc[int(i[0])]!r}){f' and {i.size - 1} more rows' if i.size > 1 else ''}")
    return values.to_numpy(float)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of every run of True in ``mask``."""
    if not mask.any():
        return []
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))


def import_flight(path: str | os.PathLike, cmap: ChannelMap, require: tuple[str, ...] = (),
                  jobs: tuple[str, ...] = ()) -> FlightData:
    """Read ``path`` through ``cmap``: canonical channels in SI, validated, derived, unwrapped,
    resampled if asked.

    ``require`` lists further channels the caller needs, ``jobs`` the jobs (:data:`aerosim.jobs.JOBS`)
    the flight is for; a missing channel is an error naming it and the map option that supplies it.
    The repaired wraps are in ``meta["repairs"]``, the derived channels in ``meta["derived"]``.
    """
    from . import jobs as jobs_mod

    path = Path(path)
    raw = read_table(path, cmap.file)
    if raw.empty:
        raise AerosimError(f"{path}: no data rows")
    first = cmap.file.skip_rows + (2 if cmap.file.header else 1)   # file row of data row 0
    columns = [str(c) for c in raw.columns]
    raw.columns = columns
    absent = [(s.channel, c) for s in cmap.channels for c in s.columns if c not in columns]
    absent += [(d.channel, c) for d in cmap.derived for c in d.columns if c not in columns]
    if cmap.time_column is not None and cmap.time_column not in columns:
        absent.insert(0, ("time_s", cmap.time_column))
    if absent:
        raise AerosimError(f"{cmap.source}: column(s) not in {path}: "
                           + ", ".join(f"{col!r} (for {ch}){did_you_mean(col, columns)}" for ch, col in absent)
                           + f"; the file's columns are {', '.join(columns)}")
    provides = set(cmap.provides)
    lacking = [c for c in require if c not in provides]
    for job in jobs:
        lon = jobs_mod.is_longitudinal(provides)
        lacking += [c for c in jobs_mod.missing(job, provides, lon) if c not in lacking]
    if lacking:
        raise AerosimError(f"{cmap.source}: {jobs_mod.explain_missing(lacking, 'the job')} (file {path}); "
                           "the map does not give them")
    for d in cmap.derived:
        need = [c for c in d.reads if c not in provides]
        if need:
            raise AerosimError(f"{cmap.source}: derived.{d.channel} = {d.method!r} reads {', '.join(need)}, which "
                               "the map does not give")
    n = len(raw)
    if cmap.time_column is not None:
        t = _numeric(raw[cmap.time_column], path, cmap.time_column, first) * cmap.time_factor
        nan = np.flatnonzero(~np.isfinite(t))
        if nan.size:
            raise AerosimError(f"{path}: time column {cmap.time_column!r} is missing at "
                               f"{_rows(int(nan[0]), first=first)}"
                               f"{f' and {nan.size - 1} more rows' if nan.size > 1 else ''}")
        dt = np.diff(t)
        if (back := np.flatnonzero(dt < 0)).size:
            i = int(back[0])
            raise AerosimError(f"{path}: time column {cmap.time_column!r} goes back at {_rows(i, i + 1, first)} "
                               f"({t[i]:.6g} s then {t[i + 1]:.6g} s){_more(back)}")
        if (dup := np.flatnonzero(dt == 0)).size:
            i = int(dup[0])
            raise AerosimError(f"{path}: time column {cmap.time_column!r} repeats {t[i]:.6g} s at "
                               f"{_rows(i, i + 1, first)}{_more(dup)}")
    else:
        t = np.arange(n) / cmap.time_rate_hz
    used = {c for s in cmap.channels for c in s.columns} | {c for d in cmap.derived for c in d.columns}
    cols = {c: _bridge(t, _numeric(raw[c], path, c, first), cmap.max_gap_s, path, c, first) for c in used}
    out: dict[str, np.ndarray] = {}
    for spec in cmap.channels:
        x = spec.expression.evaluate(cols) if spec.expression is not None else cols[spec.column]
        x = x * spec.factor + spec.offset
        if not np.all(np.isfinite(x)):
            k = int(np.flatnonzero(~np.isfinite(x))[0])
            raise AerosimError(f"{path}: channels.{spec.channel} = {spec.column!r} is not finite at "
                               f"{_rows(k, first=first)}")
        out[spec.channel] = x
        _check_range(spec, x, path, first)
    repairs = []
    for c in cmap.unwrap:
        if c in out:
            out[c], found = repair_wraps(t, out[c], c, f"{path}: column {_source_of(cmap, c)!r} (-> {c})",
                                         cmap.wrap_step_rad, first_row=first, theta=out.get("theta_rad"))
            repairs += [r.as_dict() for r in found]
    derived = _derive(cmap, out, cols, path, first, t.size)
    _check_accelerometers(cmap, out, path)
    frame = pd.DataFrame({"time_s": t, **out})
    from .unitcheck import check_kinematic_units

    check_kinematic_units(frame, f"{path} through {cmap.source}")
    if cmap.rate_hz is not None:
        frame = resample(frame, cmap.rate_hz)
    return FlightData(frame, {"source": str(path), "channel_map": cmap.source, "repairs": repairs,
                              "derived": derived})


def _source_of(cmap: ChannelMap, channel: str) -> str:
    return next(s.column for s in cmap.channels if s.channel == channel)


def _derive(cmap: ChannelMap, out: dict[str, np.ndarray], cols: dict[str, np.ndarray], path, first: int,
            n: int) -> dict:
    """Fill ``out`` with the map's derived channels (altitudes first: Mach may need one)."""
    order = sorted(cmap.derived, key=lambda d: 0 if d.channel in ("h_m", "p_static_pa") else 1)
    done = {}
    for d in order:
        missing = [c for c in d.reads if c not in out]
        if missing:
            raise AerosimError(f"{cmap.source}: derived.{d.channel} reads {', '.join(missing)}, which is derived "
                               "after it or not given")
        temp = None
        if d.temperature is not None:
            temp = _to_kelvin(cols[d.temperature[0]], d.temperature[1], f"{cmap.source}: derived.{d.channel}")
            if np.any(temp <= 0):
                k = int(np.flatnonzero(temp <= 0)[0])
                raise AerosimError(f"{path}: column {d.temperature[0]!r} gives {temp[k]:.4g} K at "
                                   f"{_rows(k, first=first)}; is the unit right?")
        if d.method == "static_pressure":
            x = airdata.pressure_altitude(out["p_static_pa"])
        elif d.method == "density":
            rho = (np.full(n, d.density) if isinstance(d.density, float)
                   else cols[d.density[0]] * unit_factor(d.density[1], "kg/m**3", f"{cmap.source}: derived.h_m"))
            x = airdata.density_altitude(rho)
        elif d.method == "altitude":
            x = airdata.static_pressure(out["h_m"])
        else:
            a = airdata.speed_of_sound(temp, out.get("h_m"))
            x = out["tas_m_s"] / a if d.method == "tas" else out["mach"] * a
        out[d.channel] = x
        how = airdata.METHODS[d.channel][d.method][1]
        done[d.channel] = (f"from {d.temperature[0]!r} static temperature and " if temp is not None else "") + how
        spec = ChannelSpec(d.channel, f"derived.{d.channel}", canonical_unit(d.channel), 1.0)
        _check_range(spec, x, path, first)
    return done


def _to_kelvin(x: np.ndarray, unit: str, where: str) -> np.ndarray:
    import pint

    ureg = _registry()
    try:
        return np.asarray(ureg.Quantity(np.asarray(x, float), _UNIT_ALIASES.get(unit, unit)).to("kelvin").magnitude)
    except (pint.errors.DimensionalityError, pint.errors.UndefinedUnitError, ValueError, TypeError) as exc:
        raise AerosimError(f"{where}.temperature: unit {unit!r} is not a temperature ({exc})") from None


def _more(idx: np.ndarray) -> str:
    return f" and at {idx.size - 1} more place(s)" if idx.size > 1 else ""


def _bridge(t: np.ndarray, x: np.ndarray, max_gap_s: float, path, column: str, first: int = 2) -> np.ndarray:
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
            raise AerosimError(f"{path}: column {column!r} is missing (NaN or empty) at {_rows(int(a), int(b), first)}, "
                               f"{b - a + 1} sample(s) over {span:.3g} s, longer than options.max_gap_s = "
                               f"{max_gap_s:g} s")
    return np.interp(t, t[good], x[good])


def _check_range(spec: ChannelSpec, x: np.ndarray, path, first: int = 2) -> None:
    lo, hi = PLAUSIBLE.get(spec.channel, _SURFACE_RANGE if spec.channel.endswith("_rad")
                           else _FRACTION_RANGE if spec.channel.endswith("_frac") else (-np.inf, np.inf))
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
                       f"{worst:.4g} {unit} at {_rows(int(a), int(b), first)}, outside the physical range "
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

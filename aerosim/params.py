"""Parameter sets of the structured model as data (JSON), with value, 1-sigma std and free flag.

A parameter set holds, for every gain of :data:`aerosim.catalog.CATALOG`, the 12 parameters of
Eq. 16-17 (:data:`aerosim.mach.PARAM_NAMES`). A parameter's full name is
``<coefficient>.<gain>.<parameter>``, e.g. ``CL.F_uw.Fsup`` (Table 1's ``F2sup^L``).

File format (``format: aerosim.parameters``, ``version: 1``)::

    {
      "format": "aerosim.parameters",
      "version": 1,
      "name": "FTB1 preflight",
      "description": "...",
      "gains": {
        "CD.F_uu": {
          "F0":   {"value": 0.059, "std": 0.006, "free": true},
          "m":    {"value": 1.0,   "std": 0.0,   "free": false},
          ... all 12 parameters ...
        },
        ... every gain of the catalog ...
      }
    }

A vehicle with additional inputs (vehicle.toml ``[inputs.<surface>]``) has their gains after the
paper's, and the file says which inputs act on which coefficients::

      "inputs": {"stabiliser": ["CD", "CL", "Cm"]},

and a vehicle whose model goes beyond the paper's terms (vehicle.toml ``[model.terms]``) has
their gains between the paper's and the inputs', the file saying which (and the reference speed of
a ``speed`` term)::

      "terms": {"CS": ["vww", "vwww"], "Cm": ["uwww", "speed"]},
      "v_ref_m_s": 55.0,

A set an identification made records the flight conditions it was identified over (the 0.5 %
and 99.5 % quantiles of its states, :mod:`aerosim.envelope`), which the diagnosis compares with
the flight it is given::

      "envelope": {"mach": [0.57, 1.09], "alpha_deg": [0.9, 7.2], "beta_deg": [0.02, 0.06],
                   "q_hat": [-0.0017, 0.0014], "de_deg": [-1.2, 0.1]},

Every gain of the catalog must be present, with all 12 parameters, each with ``value`` (finite),
``std`` (finite, >= 0) and ``free`` (boolean). Anything else is refused with a message naming the
file and the field.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

from functools import lru_cache

from .catalog import COEFFICIENTS, Term, catalog_with, check_terms, input_of, term
from .errors import ParameterError, check_keys, did_you_mean
from .fileio import atomic_write_json
from .mach import N_PARAMS, NEUTRAL_SHAPE, PARAM_NAMES, VALID_MACH_RANGE, check_mach_parameters, mach_function

FORMAT = "aerosim.parameters"
VERSION = 1
#: Largest magnitude of any value or std: beyond it a number is a typo or a unit slip, and the
#: model's sums would overflow (a gain of 1e300 replays as inf, then NaN).
ABSURD = 1e6
_TOP_KEYS = ("format", "version", "name", "description", "inputs", "terms", "v_ref_m_s", "envelope", "gains")
#: The flight conditions a set can record it was identified over (``envelope``: quantity -> [low, high]).
ENVELOPE_QUANTITIES = ("mach", "alpha_deg", "beta_deg", "q_hat", "de_deg")
_PARAM_INDEX = {p: i for i, p in enumerate(PARAM_NAMES)}
_VALIDITY_GRID = np.linspace(*VALID_MACH_RANGE, 121)


def split_name(name: str, inputs: Mapping[str, tuple[str, ...]] | None = None,
               terms: Mapping[str, tuple[str, ...]] | None = None) -> tuple[int, int]:
    """(gain index, parameter index) of a full parameter name such as ``CL.F_uw.Fsup``, in the
    catalog of the paper extended by further ``terms`` and additional ``inputs``
    (:func:`aerosim.catalog.catalog_with`)."""
    gain, _, param = name.rpartition(".")
    if not gain or param not in _PARAM_INDEX:
        raise ParameterError(f"{name!r} is not a parameter name '<coefficient>.<gain>.<parameter>' "
                             f"with parameter one of {', '.join(PARAM_NAMES)}")
    index = _gain_index(_key(inputs, terms))
    if gain not in index:
        if inputs or terms:
            import difflib

            close = difflib.get_close_matches(gain, list(index), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise ParameterError(f"parameter {name!r}: unknown gain {gain!r}{hint}")
        try:
            term(gain)
        except KeyError as exc:
            raise ParameterError(f"parameter {name!r}: {exc.args[0]}") from None
    return index[gain], _PARAM_INDEX[param]


def _key(inputs: Mapping[str, tuple[str, ...]] | None, terms: Mapping[str, tuple[str, ...]] | None = None) -> tuple:
    return (tuple((k, tuple(v)) for k, v in (inputs or {}).items()),
            tuple((k, tuple(v)) for k, v in (terms or {}).items()))


@lru_cache(maxsize=64)
def _catalog(key: tuple) -> tuple[Term, ...]:
    return catalog_with(dict(key[0]), dict(key[1]))


@lru_cache(maxsize=64)
def _gain_index(key: tuple) -> dict[str, int]:
    return {t.name: i for i, t in enumerate(_catalog(key))}


@lru_cache(maxsize=64)
def _gain_names(key: tuple) -> tuple[str, ...]:
    return tuple(t.name for t in _catalog(key))


@lru_cache(maxsize=64)
def _parameter_names(key: tuple) -> tuple[str, ...]:
    return tuple(f"{g}.{p}" for g in _gain_names(key) for p in PARAM_NAMES)


def all_parameter_names(inputs: Mapping[str, tuple[str, ...]] | None = None,
                        terms: Mapping[str, tuple[str, ...]] | None = None) -> list[str]:
    """Full names of all parameters, gain-major in catalog order."""
    return list(_parameter_names(_key(inputs, terms)))


def _check_envelope(envelope: Any, where: str) -> dict[str, tuple[float, float]]:
    """The ``envelope`` field: each known quantity a [low, high] pair of finite numbers."""
    if not isinstance(envelope, Mapping):
        raise ParameterError(f"{where}: field 'envelope' must be an object of quantity: [low, high]")
    out = {}
    for k, v in envelope.items():
        if k not in ENVELOPE_QUANTITIES:
            raise ParameterError(f"{where}: envelope.{k}: unknown quantity{did_you_mean(k, ENVELOPE_QUANTITIES)}; "
                                 f"expected {', '.join(ENVELOPE_QUANTITIES)}")
        ok = (isinstance(v, (list, tuple)) and len(v) == 2
              and all(not isinstance(x, bool) and isinstance(x, (int, float)) and math.isfinite(x) for x in v))
        if not ok or v[0] > v[1]:
            raise ParameterError(f"{where}: envelope.{k}: must be [low, high], finite, low <= high; got {v!r}")
        out[k] = (float(v[0]), float(v[1]))
    return out


def _check_terms(terms: Any, v_ref: Any, where: str) -> tuple[dict[str, tuple[str, ...]], float | None]:
    """The ``terms`` field and the ``v_ref_m_s`` a ``speed`` term needs (:func:`aerosim.catalog.check_terms`)."""
    try:
        return check_terms(dict(terms) if isinstance(terms, Mapping) else terms, v_ref)
    except ValueError as exc:
        raise ParameterError(f"{where}: {exc}") from None


def _check_inputs(inputs: Any, where: str) -> dict[str, tuple[str, ...]]:
    """The ``inputs`` field: surface name -> the coefficients it acts on."""
    if not isinstance(inputs, Mapping):
        raise ParameterError(f"{where}: field 'inputs' must be an object of surface: [coefficients]")
    out = {}
    for surface, coefs in inputs.items():
        if (not isinstance(coefs, (list, tuple)) or not coefs
                or not all(isinstance(c, str) and c in COEFFICIENTS for c in coefs) or len(set(coefs)) < len(coefs)):
            raise ParameterError(f"{where}: inputs.{surface} must list distinct coefficients among "
                                 f"{', '.join(COEFFICIENTS)}, got {coefs!r}")
        out[str(surface)] = tuple(c for c in COEFFICIENTS if c in coefs)
    return out


@dataclass
class ParameterSet:
    """Values, 1-sigma standard deviations and free flags of every model parameter.

    Attributes
    ----------
    values : ndarray, shape (G, 12)
        Parameter values, rows in catalog order (:data:`aerosim.catalog.GAIN_NAMES`), columns in
        the order of :data:`aerosim.mach.PARAM_NAMES`. Units: a gain's ``F0``/``Fsup`` carry the
        unit of its coefficient per unit of its basis function (basis in rad, hat rates); the
        shape parameters are dimensionless.
    std : ndarray, shape (G, 12)
        1-sigma uncertainty of each value (0 when unknown or fixed).
    free : ndarray of bool, shape (G, 12)
        Whether identification may change the parameter.
    name, description : str
        Human labels, kept in the file.
    inputs : dict
        Additional inputs (surface -> coefficients it acts on), whose gains follow the paper's
        (:func:`aerosim.catalog.catalog_with`); empty for the paper's catalog.
    terms : dict
        Further terms per coefficient beyond the paper's (:func:`aerosim.catalog.extended_terms`).
    v_ref_m_s : float or None
        The reference speed of the ``speed`` terms [m/s].
    envelope : dict
        The flight conditions the set was identified over (quantity of
        :data:`ENVELOPE_QUANTITIES` -> (low, high)); empty for a set no flight made.
    """

    values: np.ndarray
    std: np.ndarray
    free: np.ndarray
    name: str = ""
    description: str = ""
    source: str = field(default="", compare=False)
    inputs: dict[str, tuple[str, ...]] = field(default_factory=dict)
    terms: dict[str, tuple[str, ...]] = field(default_factory=dict)
    v_ref_m_s: float | None = None
    envelope: dict[str, tuple[float, float]] = field(default_factory=dict)

    def __post_init__(self):
        self.envelope = _check_envelope(self.envelope, self.source or "parameter set")
        self.inputs = _check_inputs(self.inputs, self.source or "parameter set")
        self.terms, self.v_ref_m_s = _check_terms(self.terms, self.v_ref_m_s, self.source or "parameter set")
        shape = (len(self.catalog), N_PARAMS)
        self.values = np.array(self.values, dtype=float)
        self.std = np.array(self.std, dtype=float)
        self.free = np.array(self.free, dtype=bool)
        for label, arr in (("values", self.values), ("std", self.std), ("free", self.free)):
            if arr.shape != shape:
                raise ParameterError(f"parameter set {label} must have shape {shape}, got {arr.shape}")

    # ------------------------------------------------------------------ construction
    @property
    def catalog(self) -> tuple[Term, ...]:
        """The terms whose gains this set holds, in row order: the paper's, then the inputs'."""
        return _catalog(_key(self.inputs, self.terms))

    @property
    def gain_names(self) -> tuple[str, ...]:
        return _gain_names(_key(self.inputs, self.terms))

    def index(self, name: str) -> tuple[int, int]:
        """(gain row, parameter column) of a full parameter name in this set."""
        return split_name(name, self.inputs, self.terms)

    @classmethod
    def zeros(cls, name: str = "", description: str = "",
              inputs: Mapping[str, tuple[str, ...]] | None = None,
              terms: Mapping[str, tuple[str, ...]] | None = None, v_ref_m_s: float | None = None) -> "ParameterSet":
        """A parameter set whose gains are all identically zero (F0 = Fsup = 0, neutral shape)."""
        values = np.zeros((len(_catalog(_key(inputs, terms))), N_PARAMS))
        for key, v in NEUTRAL_SHAPE.items():
            values[:, _PARAM_INDEX[key]] = v
        return cls(values, np.zeros_like(values), np.zeros(values.shape, bool), name, description,
                   inputs=dict(inputs or {}), terms=dict(terms or {}), v_ref_m_s=v_ref_m_s)

    def with_inputs(self, inputs: Mapping[str, tuple[str, ...]], std: float | Mapping[str, float] = 1.0,
                    supersonic: bool = True) -> "ParameterSet":
        """A copy whose catalog has exactly the additional ``inputs``: gains already held keep their
        values; a new input's gains start at zero with ``F0`` free (and ``Fsup`` free for a
        ``supersonic`` vehicle) and prior 1-sigma ``std`` per unit of the input (a number, or one
        per input)."""
        return self.extended(inputs=inputs, std=std, supersonic=supersonic)

    def extended(self, inputs: Mapping[str, tuple[str, ...]] | None = None,
                 terms: Mapping[str, tuple[str, ...]] | None = None, v_ref_m_s: float | None = None,
                 std: float | Mapping[str, float] = 1.0, supersonic: bool = True) -> "ParameterSet":
        """A copy whose catalog has exactly these additional ``inputs`` and further ``terms``
        (None: keep this set's), as :meth:`with_inputs` describes; a further term's gains start at
        zero like a new input's, with prior 1-sigma ``std`` (a number, or per input / per gain name)."""
        inputs = self.inputs if inputs is None else inputs
        terms = self.terms if terms is None else terms
        v_ref = v_ref_m_s if v_ref_m_s is not None else self.v_ref_m_s
        out = ParameterSet.zeros(self.name, self.description, inputs, terms,
                                 v_ref if any("speed" in v for v in terms.values()) else None)
        out.source = self.source
        mine = {n: i for i, n in enumerate(self.gain_names)}
        for gi, t in enumerate(out.catalog):
            if t.name in mine:
                k = mine[t.name]
                out.values[gi], out.std[gi], out.free[gi] = self.values[k], self.std[k], self.free[k]
            else:
                sd = (std.get(input_of(t), std.get(t.name, 1.0)) if isinstance(std, Mapping) else std)
                for p in ("F0",) + (("Fsup",) if supersonic else ()):
                    out.free[gi, _PARAM_INDEX[p]] = True
                    out.std[gi, _PARAM_INDEX[p]] = sd
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "<dict>") -> "ParameterSet":
        """Build and validate a parameter set from the JSON structure of the module docstring."""
        where = source
        if not isinstance(data, Mapping):
            raise ParameterError(f"{where}: top level must be a JSON object")
        check_keys(data, _TOP_KEYS, f"{where}: top level", ParameterError)
        if data.get("format") != FORMAT:
            raise ParameterError(f"{where}: field 'format' must be {FORMAT!r}, got {data.get('format')!r}")
        if data.get("version") != VERSION:
            raise ParameterError(f"{where}: field 'version' must be {VERSION}, got {data.get('version')!r}")
        gains = data.get("gains")
        if not isinstance(gains, Mapping):
            raise ParameterError(f"{where}: field 'gains' missing or not an object")
        inputs = _check_inputs(data.get("inputs", {}), where)
        terms, v_ref = _check_terms(data.get("terms", {}), data.get("v_ref_m_s"), where)
        index = _gain_index(_key(inputs, terms))
        unknown = [g for g in gains if g not in index]
        if unknown and (inputs or terms):
            raise ParameterError(f"{where}: gains: unknown gain(s) {', '.join(unknown[:5])}"
                                 f"{did_you_mean(unknown[0], list(index))}")
        if unknown:
            details = []
            for g in unknown[:5]:
                try:
                    term(g)
                except KeyError as exc:
                    details.append(exc.args[0])
            raise ParameterError(f"{where}: gains: {'; '.join(details)}")
        missing = [g for g in index if g not in gains]
        if missing:
            more = f" and {len(missing) - 5} more" if len(missing) > 5 else ""
            raise ParameterError(f"{where}: gains: missing {', '.join(missing[:5])}{more}")
        shape = (len(index), N_PARAMS)
        values, std, free = np.zeros(shape), np.zeros(shape), np.zeros(shape, bool)
        for gname, entry in gains.items():
            gi = index[gname]
            if not isinstance(entry, Mapping):
                raise ParameterError(f"{where}: gains.{gname} must be an object of parameters")
            extra = [k for k in entry if k not in _PARAM_INDEX]
            if extra:
                raise ParameterError(f"{where}: gains.{gname}: unknown parameter(s) {', '.join(extra)}"
                                     f"{did_you_mean(extra[0], PARAM_NAMES)}; expected {', '.join(PARAM_NAMES)}")
            for pname, pi in _PARAM_INDEX.items():
                fld = f"{where}: gains.{gname}.{pname}"
                if pname not in entry:
                    raise ParameterError(f"{fld}: missing")
                p = entry[pname]
                if not isinstance(p, Mapping):
                    raise ParameterError(f"{fld}: must be an object with value, std, free")
                for key in ("value", "std", "free"):
                    if key not in p:
                        raise ParameterError(f"{fld}.{key}: missing")
                extra = [k for k in p if k not in ("value", "std", "free")]
                if extra:
                    raise ParameterError(f"{fld}: unknown field(s) {', '.join(extra)}"
                                         f"{did_you_mean(extra[0], ('value', 'std', 'free'))}")
                for key in ("value", "std"):
                    v = p[key]
                    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                        raise ParameterError(f"{fld}.{key}: must be a finite number, got {v!r}")
                if p["std"] < 0:
                    raise ParameterError(f"{fld}.std: must be >= 0, got {p['std']!r}")
                if not isinstance(p["free"], bool):
                    raise ParameterError(f"{fld}.free: must be true or false, got {p['free']!r}")
                values[gi, pi], std[gi, pi], free[gi, pi] = p["value"], p["std"], p["free"]
        pset = cls(values, std, free, str(data.get("name", "")), str(data.get("description", "")), source,
                   inputs=inputs, terms=terms, v_ref_m_s=v_ref,
                   envelope=_check_envelope(data.get("envelope", {}), where))
        pset.validate(where)
        return pset

    @classmethod
    def load(cls, path: str | os.PathLike) -> "ParameterSet":
        """Load and validate a parameter-set JSON file."""
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise ParameterError(f"{path}: cannot read parameter file ({exc.strerror})") from None
        try:
            data = json.loads(text, parse_constant=lambda c: float(c))
        except json.JSONDecodeError as exc:
            raise ParameterError(f"{path}: not valid JSON (line {exc.lineno}, column {exc.colno}: "
                                 f"{exc.msg})") from None
        return cls.from_dict(data, source=str(path))

    # ------------------------------------------------------------------ output
    def to_dict(self) -> dict:
        """The JSON structure of the module docstring."""
        gains = {}
        for gi, gname in enumerate(self.gain_names):
            gains[gname] = {p: {"value": float(self.values[gi, pi]), "std": float(self.std[gi, pi]),
                                "free": bool(self.free[gi, pi])}
                            for pi, p in enumerate(PARAM_NAMES)}
        out = {"format": FORMAT, "version": VERSION, "name": self.name, "description": self.description}
        if self.inputs:
            out["inputs"] = {k: list(v) for k, v in self.inputs.items()}
        if self.terms:
            out["terms"] = {k: list(v) for k, v in self.terms.items()}
        if self.v_ref_m_s is not None:
            out["v_ref_m_s"] = self.v_ref_m_s
        if self.envelope:
            out["envelope"] = {k: [lo, hi] for k, (lo, hi) in self.envelope.items()}
        return {**out, "gains": gains}

    def save(self, path: str | os.PathLike) -> Path:
        """Validate, then write the set to ``path`` atomically (temporary file, then rename)."""
        self.validate(str(path))
        return atomic_write_json(path, self.to_dict())

    # ------------------------------------------------------------------ checks and access
    def validate(self, where: str = "parameter set") -> None:
        """Refuse non-finite entries and gains for which Eq. 16 is undefined on Mach [0, 3]."""
        rows = self.gain_names
        for label, arr in (("value", self.values), ("std", self.std)):
            bad = np.argwhere(~np.isfinite(arr))
            if bad.size:
                gi, pi = bad[0]
                raise ParameterError(f"{where}: gains.{rows[gi]}.{PARAM_NAMES[pi]}.{label} not finite")
        neg = np.argwhere(self.std < 0)
        if neg.size:
            gi, pi = neg[0]
            raise ParameterError(f"{where}: gains.{rows[gi]}.{PARAM_NAMES[pi]}.std negative")
        for label, arr in (("value", self.values), ("std", self.std)):
            big = np.argwhere(np.abs(arr) > ABSURD)
            if big.size:
                gi, pi = big[0]
                raise ParameterError(f"{where}: gains.{rows[gi]}.{PARAM_NAMES[pi]}.{label} = "
                                     f"{arr[gi, pi]:.4g} is numerically absurd (|{label}| > {ABSURD:g})")
        try:
            check_mach_parameters(self.values, names=rows)
        except ParameterError as exc:
            raise ParameterError(f"{where}: {exc}") from None
        with np.errstate(all="ignore"):
            gains = mach_function(_VALIDITY_GRID, self.values)
        bad = np.argwhere(~np.isfinite(gains) | (np.abs(gains) > ABSURD))
        if bad.size:
            k, gi = bad[0]
            raise ParameterError(f"{where}: gains.{rows[gi]}: Eq. 16 gives {gains[k, gi]:.4g} at Mach "
                                 f"{_VALIDITY_GRID[k]:.2f} (not finite or |F| > {ABSURD:g}); check its shape "
                                 f"parameters")

    def copy(self) -> "ParameterSet":
        return ParameterSet(self.values.copy(), self.std.copy(), self.free.copy(),
                            self.name, self.description, self.source, dict(self.inputs), dict(self.terms),
                            self.v_ref_m_s, dict(self.envelope))

    def value(self, name: str) -> float:
        gi, pi = self.index(name)
        return float(self.values[gi, pi])

    def set(self, name: str, value: float | None = None, std: float | None = None,
            free: bool | None = None) -> "ParameterSet":
        """Set a parameter's value, std and/or free flag in place; returns self for chaining."""
        gi, pi = self.index(name)
        if value is not None:
            self.values[gi, pi] = value
        if std is not None:
            self.std[gi, pi] = std
        if free is not None:
            self.free[gi, pi] = free
        return self

    def set_gain(self, gain: str, **params: float) -> "ParameterSet":
        """Set several parameters of one gain, e.g. ``set_gain('CL.F_uw', F0=4.41, Fsup=8.14)``."""
        for pname, v in params.items():
            self.set(f"{gain}.{pname}", v)
        return self

    def names(self, which: Iterable[tuple[int, int]] | None = None) -> list[str]:
        if which is None:
            return all_parameter_names(self.inputs, self.terms)
        names = self.gain_names
        return [f"{names[g]}.{PARAM_NAMES[p]}" for g, p in which]

    @property
    def free_indices(self) -> np.ndarray:
        """(k, 2) array of (gain, parameter) indices of the free parameters, gain-major."""
        return np.argwhere(self.free)

    @property
    def free_names(self) -> list[str]:
        return self.names(map(tuple, self.free_indices))

    def free_vector(self) -> np.ndarray:
        return self.values[self.free]

    def with_free_vector(self, vector: np.ndarray) -> "ParameterSet":
        """A copy with the free parameters (in :attr:`free_names` order) replaced by ``vector``."""
        out = self.copy()
        out.values[self.free] = np.asarray(vector, dtype=float)
        return out

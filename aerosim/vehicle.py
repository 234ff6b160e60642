"""Vehicle description (``vehicle.toml``): geometry, mass, inertia, surfaces, control mixing, sensors.

Units in the file are carried by the key names (``_m``, ``_kg``, ``_kg_m2``, ``_deg``, ``_s``,
``_hz``); :class:`Vehicle` holds SI and radians only. Positions are given in the *structural frame*
used by JSBSim: x aft from the nose, y right, z up, in metres. :meth:`Vehicle.to_body` turns a
structural position into a body-axis offset from the centre of gravity (x forward, y right, z down).

The control mixing maps surface positions to the model's pseudo-controls (Eq. 29-30)::

    [controls.de]            # symmetric elevon = elevator
    elevon_left = 0.5
    elevon_right = 0.5

so ``de = 0.5 elevon_left + 0.5 elevon_right``. Any vehicle with named surfaces (elevator, ailerons,
rudder, elevons) is described the same way.

Further control inputs (a trim stabiliser, flaps, spoilers, a speed brake) are surfaces that are
not mixed into a pseudo-control but act through their own gains (:func:`aerosim.catalog.input_terms`)::

    [inputs.stabiliser]
    coefficients = ["CD", "CL", "Cm"]   # the coefficients it acts on
    prior_std = 1.0                     # prior 1-sigma of its gains per rad (default 1)

The surface is replayed from its recorded channel ``stabiliser_rad`` like every other surface. A
landing gear or a speed brake measured as a fraction of its travel is a surface with
``position = "fraction"`` (limits ``min``, ``max``, default 0 and 1; ``rate_limit_per_s``), recorded
as ``gear_frac``.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from .errors import VehicleError, check_keys

#: The keys vehicle.toml may hold, per table; anything else is refused (a number in other units
#: such as ``mass_lb`` would otherwise be silently lost).
KNOWN_KEYS: dict[str, tuple[str, ...]] = {
    "": ("vehicle", "reference", "mass", "surfaces", "controls", "inputs", "sensors", "propulsion", "model",
         "known"),
    "vehicle": ("name", "description"),
    "reference": ("area_m2", "length_m", "span_m", "mrp_m"),
    "mass": ("mass_kg", "cg_m", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "ixz_kg_m2"),
    "surfaces": ("name", "position", "min_deg", "max_deg", "min", "max", "tau_s", "rate_limit_deg_s",
                 "rate_limit_per_s"),
    "sensors": ("name", "position_m", "rate_hz", "noise"),
    "propulsion": ("position_m", "direction_body"),
    "model": ("max_mach", "terms", "v_ref_m_s"),
    "known": ("mass", "inertia", "cg"),
    "inputs": ("coefficients", "prior_std"),
}

PSEUDO_CONTROLS = ("de", "da", "dr")


#: How a surface's position is measured: an angle (channel ``<name>_rad``), or a fraction of its
#: travel (``<name>_frac``: a landing gear or speed brake extension, 0 retracted .. 1 extended).
POSITION_UNITS = {"angle": "_rad", "fraction": "_frac"}


@dataclass(frozen=True)
class Surface:
    """A control surface with position limits and a first-order, rate-limited actuator.

    Attributes
    ----------
    name : str
    min_rad, max_rad : float — position limits [rad] (a fraction's limits, for ``position = "fraction"``)
    tau_s : float — actuator time constant [s] (0: ideal)
    rate_limit_rad_s : float — actuator rate limit [rad/s] (a fraction's per second; inf: none)
    position : str — ``angle`` or ``fraction`` (:data:`POSITION_UNITS`)
    """

    name: str
    min_rad: float
    max_rad: float
    tau_s: float
    rate_limit_rad_s: float
    position: str = "angle"

    @property
    def channel(self) -> str:
        """The flight-data channel of its position: ``<name>_rad``, or ``<name>_frac`` for a fraction."""
        return self.name + POSITION_UNITS[self.position]


@dataclass(frozen=True)
class Sensor:
    """A sensor package: where it sits, how fast it samples and how noisy its channels are.

    Attributes
    ----------
    name : str
    position_m : ndarray (3,) — structural frame [m]
    rate_hz : float — sample rate [Hz]
    noise : dict — channel name (unit-suffixed, e.g. ``q_rad_s``) → 1-sigma noise in that unit
    """

    name: str
    position_m: np.ndarray
    rate_hz: float
    noise: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Thrust:
    """A propulsive force measured in flight (channel ``thrust_n``) acting along a fixed line.

    Attributes
    ----------
    position_m : ndarray (3,) — a point of the thrust line, structural frame [m]
    direction_body : ndarray (3,) — unit vector of the thrust in body axes (x fwd, y right, z down)
    """

    position_m: np.ndarray
    direction_body: np.ndarray


@dataclass(frozen=True)
class Vehicle:
    """Everything about a vehicle except its aerodynamics.

    Attributes
    ----------
    name : str — also the JSBSim model name
    area_m2 : float — reference area S of Eq. 9 [m^2]
    length_m : float — reference length L of Eq. 9-10 [m]
    span_m : float — wing span b [m]
    mrp_m : ndarray (3,) — moment reference point, structural frame [m]
    mass_kg : float
    cg_m : ndarray (3,) — centre of gravity, structural frame [m]
    inertia_kg_m2 : ndarray (3, 3) — body-axis inertia tensor about the CG,
        [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]] with Ixz = integral of x z dm
    ixz_kg_m2 : float — the product of inertia Ixz as given in the file
    surfaces : tuple of Surface
    mixing : dict — pseudo-control ('de', 'da', 'dr') → {surface name: weight}
    sensors : tuple of Sensor
    thrust : Thrust or None — a measured thrust input ([propulsion]); None for a glider
    max_mach : float — the structured model is used up to this Mach number ([model] max_mach;
        a subsonic-only vehicle sets it below 1 and its supersonic parameters stay fixed)
    inputs : dict — additional input (a surface not in the mixing) → the coefficients it acts on
        through its own gains ([inputs.<surface>]), in file order
    input_prior_std : dict — additional input → prior 1-sigma of its gains per rad
    terms : dict — coefficient → further terms beyond the paper's ([model.terms]:
        :func:`aerosim.catalog.check_term`), e.g. ``{"CS": ("vww",), "Cm": ("uwww", "speed")}``
    v_ref_m_s : float or None — reference speed of the ``speed`` terms ([model] v_ref_m_s) [m/s]
    known : the mass properties known exactly (``[known] mass = true``, ``inertia``, ``cg``, e.g.
        from weighing): the gap diagnosis offers no candidate that contradicts them
    source : str — the file it was read from
    """

    name: str
    area_m2: float
    length_m: float
    span_m: float
    mrp_m: np.ndarray
    mass_kg: float
    cg_m: np.ndarray
    ixx_kg_m2: float
    iyy_kg_m2: float
    izz_kg_m2: float
    ixz_kg_m2: float
    surfaces: tuple[Surface, ...]
    mixing: dict[str, dict[str, float]]
    sensors: tuple[Sensor, ...] = ()
    description: str = ""
    thrust: Thrust | None = None
    max_mach: float = 3.0
    known: frozenset[str] = frozenset()
    source: str = ""
    inputs: dict[str, tuple[str, ...]] = field(default_factory=dict)
    input_prior_std: dict[str, float] = field(default_factory=dict)
    terms: dict[str, tuple[str, ...]] = field(default_factory=dict)
    v_ref_m_s: float | None = None

    @property
    def subsonic_only(self) -> bool:
        return self.max_mach < 1.0

    def parameters_for(self, params):
        """``params`` with the gains of exactly this vehicle's additional inputs: the gains it holds
        are kept, a missing input's start at zero, free, with the input's ``prior_std``; F0 only
        for a subsonic vehicle (:meth:`aerosim.params.ParameterSet.with_inputs`)."""
        if params.inputs == self.inputs and params.terms == self.terms and params.v_ref_m_s == self.v_ref_m_s:
            return params
        return params.extended(inputs=self.inputs, terms=self.terms, v_ref_m_s=self.v_ref_m_s,
                               std=self.input_prior_std, supersonic=not self.subsonic_only)

    def input_channels(self) -> list[str]:
        """The recorded channels of the additional inputs (``<surface>_rad`` or ``_frac``)."""
        return [self.surface(name).channel for name in self.inputs]

    def thrust_loads(self, thrust_n) -> dict[str, np.ndarray]:
        """Body-axis force [N] and moment about the CG [N m] of a thrust history along the thrust line."""
        if self.thrust is None:
            raise VehicleError(f"{self.source or self.name}: no [propulsion] table, so no thrust line")
        T = np.asarray(thrust_n, float)
        d = self.thrust.direction_body
        r = self.to_body(self.thrust.position_m)
        m = np.cross(r, d)
        return {"fx_n": T * d[0], "fy_n": T * d[1], "fz_n": T * d[2],
                "mx_nm": T * m[0], "my_nm": T * m[1], "mz_nm": T * m[2]}

    @property
    def inertia_kg_m2(self) -> np.ndarray:
        return np.array([[self.ixx_kg_m2, 0.0, -self.ixz_kg_m2],
                         [0.0, self.iyy_kg_m2, 0.0],
                         [-self.ixz_kg_m2, 0.0, self.izz_kg_m2]])

    def to_body(self, position_m) -> np.ndarray:
        """Body-axis offset (x fwd, y right, z down) [m] of a structural-frame position from the CG."""
        d = np.asarray(position_m, float) - self.cg_m
        return np.array([-d[0], d[1], -d[2]])

    def surface(self, name: str) -> Surface:
        for s in self.surfaces:
            if s.name == name:
                return s
        raise VehicleError(f"{self.source or self.name}: no surface named {name!r}; "
                           f"surfaces are {', '.join(s.name for s in self.surfaces)}")

    def pseudo_controls(self, positions: Mapping[str, Any]) -> dict[str, np.ndarray]:
        """Model controls (de, da, dr) [rad] from surface positions [rad] via the mixing table."""
        out = {}
        for ctrl in PSEUDO_CONTROLS:
            total = 0.0
            for surf, w in self.mixing.get(ctrl, {}).items():
                total = total + w * np.asarray(positions[surf], float)
            out[ctrl] = total
        return out

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Vehicle":
        """Read and validate a vehicle.toml (a file or a vehicle folder holding one)."""
        path = Path(path)
        if path.is_dir():
            path = path / "vehicle.toml"
        try:
            with open(path, "rb") as handle:
                data = tomllib.load(handle)
        except OSError as exc:
            raise VehicleError(f"{path}: cannot read vehicle file ({exc.strerror})") from None
        except tomllib.TOMLDecodeError as exc:
            raise VehicleError(f"{path}: not valid TOML ({exc})") from None
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "<dict>") -> "Vehicle":
        _check_known_keys(data, source)
        r = _Reader(data, source)
        name = r.string("vehicle.name")
        if not name.replace("_", "").replace("-", "").isalnum():
            raise VehicleError(f"{source}: field vehicle.name must be letters, digits, '-' or '_' "
                               f"(it names the JSBSim model), got {name!r}")
        surfaces = []
        seen = set()
        for i, s in enumerate(r.table_list("surfaces")):
            sr = _Reader(s, source, prefix=f"surfaces[{i}].")
            sname = sr.string("name")
            if sname in seen:
                raise VehicleError(f"{source}: surfaces[{i}].name {sname!r} appears twice")
            seen.add(sname)
            position = s.get("position", "angle")
            if position not in POSITION_UNITS:
                raise VehicleError(f"{source}: surfaces[{i}] ({sname}).position must be one of "
                                   f"{', '.join(POSITION_UNITS)}, got {position!r}")
            tau = sr.number("tau_s", minimum=0.0)
            keys = ("min_deg", "max_deg", "rate_limit_deg_s") if position == "angle" else ("min", "max", "rate_limit_per_s")
            other = [k for k in ("min_deg", "max_deg", "rate_limit_deg_s", "min", "max", "rate_limit_per_s")
                     if k in s and k not in keys]
            if other:
                raise VehicleError(f"{source}: surfaces[{i}] ({sname}).{other[0]}: a surface whose position is "
                                   f"{'an angle' if position == 'angle' else 'a fraction'} has {', '.join(keys)}")
            if position == "angle":
                lo, hi = sr.number("min_deg"), sr.number("max_deg")
                rate = sr.number("rate_limit_deg_s", minimum=0.0, strict=True, default=float("inf"))
                lo, hi, rate = np.radians(lo), np.radians(hi), np.radians(rate)
            else:
                lo, hi = sr.number("min", default=0.0), sr.number("max", default=1.0)
                rate = sr.number("rate_limit_per_s", minimum=0.0, strict=True, default=float("inf"))
            if not lo < hi:
                raise VehicleError(f"{source}: surfaces[{i}] ({sname}): {keys[0]} must be < {keys[1]}")
            surfaces.append(Surface(sname, lo, hi, tau, rate, position))
        controls = data.get("controls", {})
        if not isinstance(controls, Mapping):
            raise VehicleError(f"{source}: field controls must be a table")
        mixing: dict[str, dict[str, float]] = {}
        for ctrl, weights in controls.items():
            if ctrl not in PSEUDO_CONTROLS:
                raise VehicleError(f"{source}: controls.{ctrl}: unknown pseudo-control; expected "
                                   f"{', '.join(PSEUDO_CONTROLS)}")
            if not isinstance(weights, Mapping):
                raise VehicleError(f"{source}: controls.{ctrl} must be a table of surface = weight")
            mixing[ctrl] = {}
            for surf, w in weights.items():
                if surf not in seen:
                    raise VehicleError(f"{source}: controls.{ctrl}.{surf}: no such surface "
                                       f"(surfaces: {', '.join(sorted(seen))})")
                if next(x for x in surfaces if x.name == surf).position != "angle":
                    raise VehicleError(f"{source}: controls.{ctrl}.{surf}: a surface whose position is a "
                                       f"fraction cannot be mixed into a deflection; make it an [inputs.{surf}]")
                if isinstance(w, bool) or not isinstance(w, (int, float)) or not np.isfinite(w):
                    raise VehicleError(f"{source}: controls.{ctrl}.{surf} must be a finite number")
                mixing[ctrl][surf] = float(w)
        inputs, input_std = _read_inputs(data.get("inputs", {}), mixing, seen, source)
        sensors = []
        for i, s in enumerate(r.table_list("sensors", required=False)):
            sr = _Reader(s, source, prefix=f"sensors[{i}].")
            noise = s.get("noise", {})
            if not isinstance(noise, Mapping):
                raise VehicleError(f"{source}: sensors[{i}].noise must be a table")
            nr = _Reader(noise, source, prefix=f"sensors[{i}].noise.")
            from .flightdata import CHANNELS

            check_keys(noise, [c for c in CHANNELS if c != "time_s"] + [x.channel for x in surfaces],
                       f"{source}: sensors[{i}].noise (channel names)", VehicleError)
            sensors.append(Sensor(sr.string("name"), sr.vector("position_m"),
                                  sr.number("rate_hz", minimum=0.0, strict=True),
                                  {k: nr.number(k, minimum=0.0) for k in noise}))
        thrust = None
        if "propulsion" in data:
            pr = _Reader(data, source)
            d = pr.vector("propulsion.direction_body")
            if not np.linalg.norm(d) > 0:
                raise VehicleError(f"{source}: field propulsion.direction_body must not be zero")
            thrust = Thrust(pr.vector("propulsion.position_m"), d / np.linalg.norm(d))
        max_mach = r.number("model.max_mach", minimum=0.0, strict=True, default=3.0)
        terms, v_ref = _read_terms(data.get("model", {}), source)
        known = data.get("known", {})
        if not isinstance(known, Mapping) or not all(isinstance(v, bool) for v in known.values()):
            raise VehicleError(f"{source}: [known] must be a table of mass, inertia, cg = true or false")
        return cls(
            name=name, thrust=thrust, max_mach=max_mach, known=frozenset(k for k, v in known.items() if v),
            description=str(data.get("vehicle", {}).get("description", "")),
            area_m2=r.number("reference.area_m2", minimum=0.0, strict=True),
            length_m=r.number("reference.length_m", minimum=0.0, strict=True),
            span_m=r.number("reference.span_m", minimum=0.0, strict=True),
            mrp_m=r.vector("reference.mrp_m"),
            mass_kg=r.number("mass.mass_kg", minimum=0.0, strict=True),
            cg_m=r.vector("mass.cg_m"),
            ixx_kg_m2=r.number("mass.ixx_kg_m2", minimum=0.0, strict=True),
            iyy_kg_m2=r.number("mass.iyy_kg_m2", minimum=0.0, strict=True),
            izz_kg_m2=r.number("mass.izz_kg_m2", minimum=0.0, strict=True),
            ixz_kg_m2=r.number("mass.ixz_kg_m2", default=0.0),
            surfaces=tuple(surfaces), mixing=mixing, sensors=tuple(sensors), source=source,
            inputs=inputs, input_prior_std=input_std, terms=terms, v_ref_m_s=v_ref)


def _read_terms(model: Any, source: str) -> tuple[dict[str, tuple[str, ...]], float | None]:
    """``[model.terms]`` (coefficient = [terms]) and ``[model] v_ref_m_s``, checked as a parameter
    set checks them (:func:`aerosim.catalog.check_terms`), the errors naming the file's fields."""
    from .catalog import check_terms

    if not isinstance(model, Mapping):
        return {}, None
    terms = model.get("terms", {})
    try:
        return check_terms(dict(terms) if isinstance(terms, Mapping) else terms, model.get("v_ref_m_s"),
                           "model.terms", "model.v_ref_m_s")
    except ValueError as exc:
        raise VehicleError(f"{source}: {exc}") from None


def _read_inputs(table: Any, mixing: dict[str, dict[str, float]], surfaces: set[str],
                 source: str) -> tuple[dict[str, tuple[str, ...]], dict[str, float]]:
    """The ``[inputs.<surface>]`` tables: each a surface of its own, with its coefficients."""
    from .catalog import COEFFICIENTS, GAIN_NAMES, input_gain

    if not isinstance(table, Mapping):
        raise VehicleError(f"{source}: [inputs] must be a table of [inputs.<surface>] tables")
    inputs: dict[str, tuple[str, ...]] = {}
    prior: dict[str, float] = {}
    for name, entry in table.items():
        where = f"{source}: inputs.{name}"
        if name not in surfaces:
            raise VehicleError(f"{where}: no such surface (surfaces: {', '.join(sorted(surfaces))}); "
                               f"an additional input is a [[surfaces]] entry with its own gains")
        mixed = [c for c, w in mixing.items() if name in w]
        if mixed:
            raise VehicleError(f"{where}: the surface is also mixed into {', '.join(mixed)} "
                               f"([controls.{mixed[0]}]); an additional input has its own gains and is "
                               f"not folded into a pseudo-control")
        if not isinstance(entry, Mapping):
            raise VehicleError(f"{where} must be a table with coefficients = [...]")
        check_keys(entry, KNOWN_KEYS["inputs"], where, VehicleError)
        coefs = entry.get("coefficients")
        if (not isinstance(coefs, list) or not coefs or not all(isinstance(c, str) for c in coefs)
                or len(set(coefs)) < len(coefs)):
            raise VehicleError(f"{where}.coefficients must be a non-empty list of distinct names among "
                               f"{', '.join(COEFFICIENTS)}, got {coefs!r}")
        bad = [c for c in coefs if c not in COEFFICIENTS]
        if bad:
            raise VehicleError(f"{where}.coefficients: unknown coefficient {bad[0]!r}; expected "
                               f"{', '.join(COEFFICIENTS)}")
        clash = [input_gain(c, name) for c in coefs if input_gain(c, name) in GAIN_NAMES]
        if clash:
            raise VehicleError(f"{where}: its gain {clash[0]} would be a gain of the paper's model; "
                               f"rename the surface")
        inputs[name] = tuple(c for c in COEFFICIENTS if c in coefs)
        sd = entry.get("prior_std", 1.0)
        if isinstance(sd, bool) or not isinstance(sd, (int, float)) or not np.isfinite(sd) or sd <= 0:
            raise VehicleError(f"{where}.prior_std must be a finite number > 0, got {sd!r}")
        prior[name] = float(sd)
    return inputs, prior


def _check_known_keys(data: Mapping[str, Any], source: str) -> None:
    check_keys(data, KNOWN_KEYS[""], f"{source}: top level", VehicleError)
    for table in ("vehicle", "reference", "mass", "propulsion", "model", "known"):
        if isinstance(data.get(table), Mapping):
            check_keys(data[table], KNOWN_KEYS[table], f"{source}: [{table}]", VehicleError)
    for table in ("surfaces", "sensors"):
        items = data.get(table)
        if isinstance(items, list):
            for i, item in enumerate(items):
                if isinstance(item, Mapping):
                    check_keys(item, KNOWN_KEYS[table], f"{source}: {table}[{i}]", VehicleError)


class _Reader:
    """Typed access to nested TOML fields with errors that name the file and the dotted field."""

    def __init__(self, data: Mapping[str, Any], source: str, prefix: str = ""):
        self.data, self.source, self.prefix = data, source, prefix

    def _get(self, dotted: str, default: Any = None, required: bool = True):
        node: Any = self.data
        for part in dotted.split("."):
            if not isinstance(node, Mapping) or part not in node:
                if not required or default is not None:
                    return default
                raise VehicleError(f"{self.source}: field {self.prefix}{dotted} missing")
            node = node[part]
        return node

    def string(self, dotted: str) -> str:
        v = self._get(dotted)
        if not isinstance(v, str) or not v:
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be a non-empty string")
        return v

    def number(self, dotted: str, minimum: float | None = None, strict: bool = False,
               default: float | None = None) -> float:
        v = self._get(dotted, default=default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or np.isnan(v):
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be a number, got {v!r}")
        if not np.isfinite(v) and v is not default:
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be finite")
        if minimum is not None and (v < minimum or (strict and v == minimum)):
            op = ">" if strict else ">="
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be {op} {minimum:g}, got {v!r}")
        return float(v)

    def vector(self, dotted: str) -> np.ndarray:
        v = self._get(dotted)
        if (not isinstance(v, list) or len(v) != 3
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
                or not np.all(np.isfinite(v))):
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be 3 finite numbers "
                               f"[x, y, z] in metres, got {v!r}")
        return np.array(v, dtype=float)

    def table_list(self, dotted: str, required: bool = True) -> list:
        v = self._get(dotted, required=required)
        if v is None:
            return []
        if not isinstance(v, list) or not all(isinstance(x, Mapping) for x in v):
            raise VehicleError(f"{self.source}: field {self.prefix}{dotted} must be an array of tables "
                               f"([[{dotted}]])")
        return v

"""Open-loop JSBSim runs of a generated aircraft: initial conditions, prescribed surfaces, recorder.

:class:`Simulator` loads an aircraft file written by :mod:`aerosim.jsbsim.xmlwriter` from its own
folder, sets initial conditions in the order JSBSim needs (and checks them after ``run_ic``), uses
Adams-Bashforth 4 integrators at a configurable step, drives the surfaces with prescribed time
histories (interpolated to each step; positions, or commands through the actuators), applies an
optional external body-axis force and moment, and records the canonical channels of
:data:`aerosim.flightdata.CHANNELS` every step. The run stops at the end time or on ground
contact; a non-finite or diverging state raises :class:`SimulationError` with the time and the
last finite state.

Couplings: a file in ``analytic`` or ``tabulated`` mode computes its coefficients in JSBSim; a
``callback`` file reads them from properties that :class:`aerosim.jsbsim.callback.CallbackCoupling`
sets each step from the numpy model, with the zero-lag scheme.
"""

from __future__ import annotations

import math
import sys
from array import array
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Callable, Mapping

import jsbsim
import numpy as np
import pandas as pd

from ..aero import StructuredAeroModel
from ..catalog import COEFFICIENTS
from ..errors import JSBSimError
from ..flightdata import IC_ORDER, FlightData
from ..vehicle import Vehicle
from .loader import check_loads_in_subprocess, load_fdm
from .units import FT, LBF, LBF_FT, PSF, SLUG
from .xmlwriter import (FCS_EXECUTE_PROP, COEFF_PROPS, CONTROL_PROPS, EXTERNAL_FORCE, EXTERNAL_MOMENT,
                        surface_cmd_prop, surface_pos_prop)

#: Initial-condition channel -> (JSBSim ic property, factor SI -> JSBSim unit).
_IC_PROPS = {
    "lat_rad": ("ic/lat-geod-rad", 1.0), "lon_rad": ("ic/long-gc-rad", 1.0),
    "h_m": ("ic/h-sl-ft", 1.0 / FT), "mach": ("ic/mach", 1.0), "tas_m_s": ("ic/vt-fps", 1.0 / FT),
    "alpha_rad": ("ic/alpha-rad", 1.0), "beta_rad": ("ic/beta-rad", 1.0),
    "phi_rad": ("ic/phi-rad", 1.0), "theta_rad": ("ic/theta-rad", 1.0), "psi_rad": ("ic/psi-true-rad", 1.0),
    "p_rad_s": ("ic/p-rad_sec", 1.0), "q_rad_s": ("ic/q-rad_sec", 1.0), "r_rad_s": ("ic/r-rad_sec", 1.0),
}
#: Read-back of each initial condition after run_ic: (property, factor JSBSim -> SI, tolerance).
_IC_CHECK = {
    "h_m": ("position/h-sl-meters", 1.0, 1e-3), "mach": ("velocities/mach", 1.0, 1e-6),
    "tas_m_s": ("velocities/vt-fps", FT, 1e-4), "alpha_rad": ("aero/alpha-rad", 1.0, 1e-7),
    "beta_rad": ("aero/beta-rad", 1.0, 1e-7), "phi_rad": ("attitude/phi-rad", 1.0, 1e-7),
    "theta_rad": ("attitude/theta-rad", 1.0, 1e-7), "psi_rad": ("attitude/psi-rad", 1.0, 1e-7),
    "p_rad_s": ("velocities/p-rad_sec", 1.0, 1e-6), "q_rad_s": ("velocities/q-rad_sec", 1.0, 1e-6),
    "r_rad_s": ("velocities/r-rad_sec", 1.0, 1e-6),
}

#: Recorded channel -> (JSBSim property, factor to SI). Specific forces are added separately.
_RECORD = {
    "time_s": ("simulation/sim-time-sec", 1.0),
    "h_m": ("position/h-sl-meters", 1.0), "h_agl_m": ("position/h-agl-ft", FT),
    "lat_rad": ("position/lat-geod-rad", 1.0), "lon_rad": ("position/long-gc-rad", 1.0),
    "tas_m_s": ("velocities/vt-fps", FT), "mach": ("velocities/mach", 1.0),
    "qbar_pa": ("aero/qbar-psf", PSF),
    "alpha_rad": ("aero/alpha-rad", 1.0), "beta_rad": ("aero/beta-rad", 1.0),
    "alphadot_rad_s": ("aero/alphadot-rad_sec", 1.0), "betadot_rad_s": ("aero/betadot-rad_sec", 1.0),
    "p_rad_s": ("velocities/p-rad_sec", 1.0), "q_rad_s": ("velocities/q-rad_sec", 1.0),
    "r_rad_s": ("velocities/r-rad_sec", 1.0),
    "phi_rad": ("attitude/phi-rad", 1.0), "theta_rad": ("attitude/theta-rad", 1.0),
    "psi_rad": ("attitude/psi-rad", 1.0),
    "fx_total_lbf": ("forces/fbx-total-lbs", 1.0), "fy_total_lbf": ("forces/fby-total-lbs", 1.0),
    "fz_total_lbf": ("forces/fbz-total-lbs", 1.0),
    "de_rad": (CONTROL_PROPS["de"], 1.0), "da_rad": (CONTROL_PROPS["da"], 1.0),
    "dr_rad": (CONTROL_PROPS["dr"], 1.0),
    **{c: (COEFF_PROPS[c], 1.0) for c in COEFFICIENTS},
}
#: Recorded whatever a run asks for: the step loop's divergence check and report, the specific forces.
_ALWAYS_RECORDED = ("time_s", "h_m", "mach", "alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s",
                    "fx_total_lbf", "fy_total_lbf", "fz_total_lbf")
#: How often (in steps) the recorded steps are checked for divergence and ground contact.
_CHECK_EVERY = 1024
_GET = jsbsim.FGPropertyNode.get_double_value
_F, _M = f"external_reactions/{EXTERNAL_FORCE}", f"external_reactions/{EXTERNAL_MOMENT}"
_EXTERNAL_COLUMNS = {"fx_n": (f"{_F}/x", 1 / LBF), "fy_n": (f"{_F}/y", 1 / LBF), "fz_n": (f"{_F}/z", 1 / LBF),
                     "mx_nm": (f"{_M}/l", 1 / LBF_FT), "my_nm": (f"{_M}/m", 1 / LBF_FT),
                     "mz_nm": (f"{_M}/n", 1 / LBF_FT)}
_EXTERNAL_MAGNITUDES = (f"{_F}/magnitude", f"{_M}/magnitude-lbsft")
#: External-input columns a run accepts: body-axis force [N] and moment [N m] at the CG.
EXTERNAL_INPUTS = tuple(_EXTERNAL_COLUMNS)


class StepContext:
    """What a run's hook sees before step ``k`` (which integrates to ``t = k dt``).

    ``get(prop)`` reads a JSBSim property (nodes cached), ``set(prop, value)`` writes one;
    ``surface(name, value)`` sets a surface's position or command (as the run's surface_input);
    ``external(fx_n=..., ..., mz_nm=...)`` sets the external body-axis load [N, N m]
    (``body_loads(fx, fy, fz, mx, my, mz)`` all six at once).
    """

    __slots__ = ("sim", "k", "t", "_nodes")

    def __init__(self, sim: "Simulator", k: int, t: float):
        self.sim, self.k, self.t = sim, k, t
        self._nodes: dict = {}

    def _n(self, prop: str):
        n = self._nodes.get(prop)
        if n is None:
            n = self._nodes[prop] = self.sim._node(prop)
        return n

    def get(self, prop: str) -> float:
        return self._n(prop).get_double_value()

    def set(self, prop: str, value: float) -> None:
        self._n(prop).set_double_value(value)

    def surface(self, name: str, value: float) -> None:
        self.sim._targets[name].set_double_value(value)

    def external(self, **loads: float) -> None:
        for c, v in loads.items():
            if c not in self.sim._ext_nodes:
                raise JSBSimError(f"unknown external load {c!r}; expected {', '.join(self.sim._ext_nodes)}")
            n, factor = self.sim._ext_nodes[c]
            n.set_double_value(v * factor)

    def body_loads(self, fx: float, fy: float, fz: float, mx: float, my: float, mz: float) -> None:
        """``external`` of all six components [N, N m] (a hook that sets them every step)."""
        e = self.sim._ext_nodes
        for c, v in (("fx_n", fx), ("fy_n", fy), ("fz_n", fz), ("mx_nm", mx), ("my_nm", my), ("mz_nm", mz)):
            n, factor = e[c]
            n.set_double_value(v * factor)


class SimulationError(JSBSimError):
    """A run went non-finite or diverged at ``time_s`` (from the run's start); ``partial`` holds what
    was recorded until then."""

    def __init__(self, message: str, partial: FlightData | None = None, time_s: float | None = None):
        super().__init__(message)
        self.partial = partial
        self.time_s = time_s


@dataclass(frozen=True)
class _RecordLayout:
    """What a run reads per recorded step (``nodes``: the recorded properties that are not
    filled in afterwards) and where each goes in the record."""

    nodes: list
    read_cols: list[int]          # each read property's column in the record
    height: int                   # the height above sea level [m] among the read properties
    time_col: int
    filled_surfaces: list[tuple[int, str]]   # (column, surface) taken from the histories
    rates: list[int]              # p, q, r among the read properties
    rate_limits: list[float]      # in JSBSim's units
    limits: np.ndarray            # each read property's bound on its magnitude: the rate and angle
                                  # limits, the largest float for the others

    @property
    def width(self) -> int:
        return len(self.nodes)


@dataclass
class SimulationResult:
    """What a run produced.

    Attributes
    ----------
    columns : channel names of ``record``'s columns
    record : array, one row per recorded step (every step, or those ``record_times`` needs), from
        the initial condition on, in SI units
    stop_reason : str — ``end_time`` or ``ground``
    coupling : str — ``xml`` or ``callback``
    dt_s : float — integration step [s]
    steps : int — JSBSim steps taken
    data : FlightData — the record as a flight (built when first asked for: a caller that only
        interpolates the record, as the diagnosis does thousands of times, reads ``columns``)
    """

    columns: pd.Index
    record: np.ndarray
    stop_reason: str
    coupling: str
    dt_s: float
    steps: int
    meta: dict = field(default_factory=dict)
    data_meta: dict = field(default_factory=dict, repr=False)

    @cached_property
    def data(self) -> FlightData:
        return FlightData(pd.DataFrame(self.record, columns=self.columns, copy=False), dict(self.data_meta))

    def channels(self) -> dict[str, np.ndarray]:
        """The record as ``{channel: column}`` (views of ``record``, no copy)."""
        return {c: self.record[:, i] for i, c in enumerate(self.columns)}


class Simulator:
    """Open-loop runs of one generated aircraft file.

    Parameters
    ----------
    aircraft_xml : path
        An aircraft file written by :func:`aerosim.jsbsim.xmlwriter.write_aircraft`.
    vehicle : Vehicle
        Its vehicle description (surfaces, mass for the specific forces).
    model : StructuredAeroModel, optional
        Required for a ``callback`` file: the model that feeds the coefficients.
    dt : float
        Integration step [s] (default 1/200 s).
    integrator : str
        JSBSim integrator for all four integrations (default ``ab4``, Adams-Bashforth 4).
    check_load : bool
        Load the file in a child process first, so that a JSBSim crash becomes an exception.
    max_rate_rad_s : float
        A body rate beyond this counts as divergence [rad/s].
    max_angle_rad : float, optional
        An angle of attack or sideslip beyond this (in magnitude) counts as divergence too [rad],
        checked on the recorded steps; None: not checked.
    extra_channels : mapping, optional
        More channels to record: name -> (JSBSim property, factor to SI).
    """

    def __init__(self, aircraft_xml, vehicle: Vehicle, model: StructuredAeroModel | None = None,
                 dt: float = 0.005, integrator: str = "ab4", check_load: bool = True,
                 max_rate_rad_s: float = 20.0, extra_channels: Mapping[str, tuple[str, float]] | None = None,
                 record: tuple[str, ...] | None = None, max_angle_rad: float | None = None):
        self.path = Path(aircraft_xml)
        self.vehicle = vehicle
        self.dt = float(dt)
        self.max_rate = float(max_rate_rad_s)
        self.max_angle = None if max_angle_rad is None else float(max_angle_rad)
        if not self.path.is_file():
            raise JSBSimError(f"{self.path}: aircraft file not found")
        text = self.path.read_text(encoding="utf-8")
        self.coupling = "xml" if f'<function name="{COEFF_PROPS["CD"]}">' in text else "callback"
        if self.coupling == "callback" and model is None:
            raise JSBSimError(f"{self.path}: a callback-mode aircraft needs model=StructuredAeroModel(...)")
        self.model = model if self.coupling == "callback" else None
        if check_load:
            check_loads_in_subprocess(self.path)
        self.fdm = load_fdm(self.path, self.dt, integrator)
        pm = self.fdm.get_property_manager()

        def node(name: str):
            n = pm.get_node(name, False)
            if n is None:
                raise JSBSimError(f"{self.path}: property {name!r} missing from the model")
            return n

        self._node = node
        keep = None if record is None else set(record) | set(_ALWAYS_RECORDED) | (
            {"alphadot_rad_s", "betadot_rad_s"} if self.coupling == "callback" else set())
        unknown = sorted(set(record or ()) - set(_RECORD) - {"ax_m_s2", "ay_m_s2", "az_m_s2"})
        if unknown:
            raise JSBSimError(f"cannot record {', '.join(unknown)}; channels are {', '.join(_RECORD)}")
        self._rec_nodes = [(ch, node(prop), k) for ch, (prop, k) in _RECORD.items() if keep is None or ch in keep]
        self._surf_names = [s.name for s in vehicle.surfaces]
        self._surf_channels = {s.channel: s.name for s in vehicle.surfaces}
        self._rec_nodes += [(ch, node(surface_pos_prop(s)), 1.0) for ch, s in self._surf_channels.items()]
        self._rec_nodes += [(ch, node(prop), k) for ch, (prop, k) in (extra_channels or {}).items()]
        names = [ch for ch, _, _ in self._rec_nodes]
        self._rate_cols = [names.index(c) for c in ("p_rad_s", "q_rad_s", "r_rad_s")]
        self._angle_cols = ((names.index("alpha_rad"), names.index("beta_rad"))
                            if "alpha_rad" in names and "beta_rad" in names else (None, None))
        self._columns = None     # the record's columns, made on the first run
        self._layouts: dict = {}
        self._factors = np.array([f for _, _, f in self._rec_nodes])
        self._adot_cols = [names.index(c) for c in ("alphadot_rad_s", "betadot_rad_s") if c in names]
        self._cmd_nodes = {s: node(surface_cmd_prop(s)) for s in self._surf_names}
        self._ext_nodes = {c: (node(prop), k) for c, (prop, k) in _EXTERNAL_COLUMNS.items()}
        self._ext_magnitudes = [node(prop) for prop in _EXTERNAL_MAGNITUDES]
        self._pos_nodes = {s: node(surface_pos_prop(s)) for s in self._surf_names}
        self._fcs_execute = node(FCS_EXECUTE_PROP)
        self._mass = node("inertia/mass-slugs")
        self._terrain = node("position/terrain-elevation-asl-ft")
        if self.coupling == "callback":
            from .callback import CallbackCoupling

            self._callback = CallbackCoupling(self.fdm, node, self.model)

    # ------------------------------------------------------------------ initial conditions
    def set_initial_conditions(self, ic: Mapping[str, float]) -> dict[str, float]:
        """Set the initial state from a dict or a flight-data row (canonical channel names).

        Needs ``h_m``, one of ``mach``/``tas_m_s``, ``alpha_rad``, ``theta_rad``; the others
        default to 0. Set in the order of :data:`aerosim.flightdata.IC_ORDER`, then checked after
        ``run_ic``; a value JSBSim did not take raises :class:`JSBSimError` naming the channel.
        """
        ic = {k: float(v) for k, v in dict(ic).items() if k in _IC_PROPS and v is not None and not
              (isinstance(v, float) and math.isnan(v))}
        for required in ("h_m", "alpha_rad", "theta_rad"):
            if required not in ic:
                raise JSBSimError(f"initial conditions: channel {required!r} missing")
        if "mach" in ic and "tas_m_s" in ic:
            ic.pop("tas_m_s")  # Mach wins: the replay's air data define the flow
        if "mach" not in ic and "tas_m_s" not in ic:
            raise JSBSimError("initial conditions: need 'mach' or 'tas_m_s'")
        for k, v in ic.items():
            if not np.isfinite(v):
                raise JSBSimError(f"initial conditions: channel {k!r} not finite")
        for k in IC_ORDER:
            if k in ic:
                prop, factor = _IC_PROPS[k]
                self.fdm[prop] = ic[k] * factor
        for k in IC_ORDER:
            if k not in ic and k in ("beta_rad", "phi_rad", "psi_rad", "p_rad_s", "q_rad_s", "r_rad_s"):
                self.fdm[_IC_PROPS[k][0]] = 0.0
        self._run_ic()
        for k, v in ic.items():
            if k in _IC_CHECK:
                prop, factor, tol = _IC_CHECK[k]
                got = self.fdm[prop] * factor
                diff = got - v
                if k in ("phi_rad", "psi_rad"):   # JSBSim reports headings in [0, 2 pi)
                    diff = (diff + math.pi) % (2 * math.pi) - math.pi
                if abs(diff) > tol * max(1.0, abs(v)):
                    raise JSBSimError(f"initial conditions: {k} = {v:.9g} requested, JSBSim has "
                                      f"{got:.9g} after run_ic")
        return ic

    #: run_ic passes: alpha-dot (and with it the alpha-dot terms of Eq. 25) is computed from the
    #: previous evaluation's accelerations, so one pass starts the integrator history from an
    #: inconsistent alpha-dot; repeated passes converge it (and both couplings to the same start).
    ic_passes = 6

    def _run_ic(self) -> None:
        if self.coupling == "callback":
            self._callback.seed(self.ic_passes)
            return
        for _ in range(self.ic_passes):
            if not self.fdm.run_ic():
                raise JSBSimError(f"{self.path}: JSBSim run_ic failed")

    # ------------------------------------------------------------------ run
    def run(self, initial: Mapping[str, float], t_end: float, surfaces: pd.DataFrame | None = None,
            surface_input: str = "position", external: pd.DataFrame | None = None,
            hook: Callable[["StepContext"], None] | None = None,
            record_times: np.ndarray | None = None, properties: pd.DataFrame | None = None) -> SimulationResult:
        """Fly open loop from ``initial`` for ``t_end`` seconds of simulation time.

        Parameters
        ----------
        initial : mapping — initial conditions (see :meth:`set_initial_conditions`)
        t_end : float — duration [s]
        surfaces : DataFrame (or mapping of arrays), optional — ``time_s`` and one ``<surface>_rad``
            column per surface of the vehicle (missing surfaces stay at 0); times relative to the
            start of the run
        surface_input : ``position`` (the columns are surface positions: the actuators are switched off)
            or ``command`` (they are commands through the actuators of vehicle.toml)
        external : DataFrame (or mapping of arrays), optional — ``time_s`` and any of
            ``fx_n, fy_n, fz_n`` [N] and ``mx_nm, my_nm, mz_nm`` [N m], body axes, applied at the CG
        hook : callable, optional — called before every step (and once before the initial
            condition) with a :class:`StepContext`, through which a closed loop (a flight-control
            system, a gust, an event) reads the state and sets surfaces, external loads and
            properties; what it sets overrides the prescribed histories for that step
        record_times : array, optional — the times (from the start of the run) at which the caller
            will interpolate the record: only the steps bracketing them are recorded (and the first
            and the last), so that linear interpolation at those times gives what a record of every
            step would; the divergence and ground checks still run every step
        properties : DataFrame, optional — ``time_s`` and JSBSim property names the aircraft declares
            (e.g. the measured states of a follower, ``aerosim/follow/phi-rad``), set every step
            (linear interpolation between rows) like the surfaces
        """
        if surface_input not in ("position", "command"):
            raise JSBSimError(f"surface_input must be 'position' or 'command', got {surface_input!r}")
        if not t_end > 0:
            raise JSBSimError(f"t_end must be > 0, got {t_end!r}")
        n_steps = int(round(t_end / self.dt))
        t_grid = np.arange(n_steps + 1) * self.dt
        surf_hist = self._interpolate(surfaces, t_grid, self._surf_channels, "surfaces")
        ext_hist = self._interpolate(external, t_grid, {c: c for c in _EXTERNAL_COLUMNS}, "external")
        prop_hist, prop_nodes = {}, {}
        if properties is not None:
            pm = self.fdm.get_property_manager()
            prop_nodes = {c: pm.get_node(c, False) for c in properties.columns if c != "time_s"}
            missing = [c for c, n in prop_nodes.items() if n is None]
            if missing:
                raise JSBSimError(f"properties: {self.path} has no property {missing[0]!r}")
            prop_hist = self._interpolate(properties, t_grid, {c: c for c in prop_nodes}, "properties")
        by_position = surface_input == "position"
        self._fcs_execute.set_double_value(0.0 if by_position else 1.0)
        self._targets = self._pos_nodes if by_position else self._cmd_nodes
        for n in self._pos_nodes.values():
            n.set_double_value(0.0)
        for n, _ in self._ext_nodes.values():  # components not given stay zero for the whole run
            n.set_double_value(0.0)
        for n in self._ext_magnitudes:
            n.set_double_value(0.0)
        self.fdm.set_sim_time(0.0)
        ctx = StepContext(self, 0, 0.0) if hook is not None else None
        if ext_hist or hook is not None:
            for n in self._ext_magnitudes:
                n.set_double_value(1.0)
        # the prescribed histories as (setter, values) pairs: plain Python in the step loop
        histories = [(self._targets[s].set_double_value, hist) for s, hist in surf_hist.items()]
        histories += [(self._ext_nodes[c][0].set_double_value, hist * self._ext_nodes[c][1])
                      for c, hist in ext_hist.items()]
        histories += [(prop_nodes[c].set_double_value, hist) for c, hist in prop_hist.items()]
        for setter, hist in histories:
            setter(float(hist[0]))
        if hook is None:   # (a hook's override lasts one step: then every history is set every step)
            # a history that never changes is set once (a thrust line's zero components, a surface at rest)
            histories = [(f, h) for f, h in histories if not np.all(h == h[0])]
        sets = [(f, h.tolist()) for f, h in histories]
        if ctx is not None:
            hook(ctx)
        applied = self.set_initial_conditions(initial)
        # The per-step work in plain Python: a recorded step appends its properties to a flat
        # buffer (one C-level map over the nodes); the time, and in position mode with no hook
        # the surfaces, are not read but filled in from the step and the histories afterwards.
        # The divergence and ground checks of recorded steps run on the buffer every
        # _CHECK_EVERY steps and at the end (vectorised; JSBSim keeps stepping a NaN state
        # harmlessly), and the run is cut at the first offending step, as a check after
        # every step would. Steps not recorded check their rates and height every step.
        layout = self._layout(hook is None and by_position)
        nodes = layout.nodes
        callback = self._callback if self.coupling == "callback" else None
        buf = array("d")
        put = buf.extend
        put(map(_GET, nodes))
        ks = [0]
        adots = [callback.alphadot_betadot] if callback is not None else None
        gp, gq, gr = (nodes[c].get_double_value for c in layout.rates)
        # ground contact: below the terrain's elevation (JSBSim's h-agl-ft is h-sl-ft less it, to
        # 2e-8 ft at 12 km, and costs three times as much to read)
        terrain_m = self._terrain.get_double_value() * FT
        height = nodes[layout.height].get_double_value
        lp, lq, lr = layout.rate_limits
        need = None if record_times is None else self._recorded_steps(np.asarray(record_times, float) / self.dt,
                                                                      n_steps)
        # (times denser than the steps, e.g. 100-Hz records at 120 Hz, need every step: the plain loop)
        need = None if need is None or need.all() else need.tolist()
        checked = 1          # rows of buf already checked (the initial state is not)
        stop = None          # (row, reason) of the first offending recorded step
        k = 0
        step = callback.step if callback is not None else self.fdm.run
        plain = need is None and ctx is None and adots is None   # every step recorded, nothing else to do
        for lo in range(1, n_steps + 1, _CHECK_EVERY):
            hi = min(lo + _CHECK_EVERY, n_steps + 1)
            unrecorded_offence = False
            if plain:
                for k in range(lo, hi):
                    for setter, hist in sets:
                        setter(hist[k])
                    step()
                    put(map(_GET, nodes))
            else:
                for k in range(lo, hi):
                    for setter, hist in sets:
                        setter(hist[k])
                    if ctx is not None:
                        ctx.k, ctx.t = k, k * self.dt
                        hook(ctx)
                    step()
                    recorded = need is None or need[k]
                    if not recorded and (-lp <= gp() <= lp and -lq <= gq() <= lq and -lr <= gr() <= lr) \
                            and height() >= terrain_m:
                        continue
                    put(map(_GET, nodes))   # (an offending step not to be recorded is recorded after all)
                    if need is not None:
                        ks.append(k)
                    if adots is not None:
                        adots.append(callback.alphadot_betadot)
                    if not recorded:
                        unrecorded_offence = True
                        break
            stop = self._first_offence(buf, checked, layout, terrain_m)
            if unrecorded_offence and stop is None:   # (its row repeats what failed: not reached)
                stop = len(buf) // layout.width - 1, "diverged"
            if stop is not None:
                break
            checked = len(buf) // layout.width
        rows = np.frombuffer(buf).reshape(-1, layout.width)
        n_rows = rows.shape[0] if stop is None else stop[0] + 1
        steps_done = np.arange(n_rows) if need is None else np.asarray(ks[:n_rows])
        rec = self._assemble(rows[:n_rows], steps_done, layout, surf_hist, adots)
        k = int(steps_done[-1]) if stop is not None else k
        if stop is not None and stop[1] == "diverged":
            self._diverged(rec, k)
        columns, record = self._record(rec)
        return SimulationResult(columns, record, "end_time" if stop is None else "ground", self.coupling,
                                self.dt, k, {"initial": applied}, self._data_meta())

    def _layout(self, surfaces_from_histories: bool) -> _RecordLayout:
        cached = self._layouts.get(surfaces_from_histories)
        if cached is not None:
            return cached
        names = [ch for ch, _, _ in self._rec_nodes]
        factors = [f for _, _, f in self._rec_nodes]
        filled = ([(names.index(ch), s) for ch, s in self._surf_channels.items()]
                  if surfaces_from_histories else [])
        skip = {names.index("time_s")} | {c for c, _ in filled}
        read = [i for i in range(len(names)) if i not in skip]
        rates = [read.index(c) for c in self._rate_cols]
        limits = np.full(len(read), sys.float_info.max)
        for c in rates:
            limits[c] = self.max_rate / abs(factors[read[c]])
        if self.max_angle is not None and self._angle_cols[0] is not None:
            for c in self._angle_cols:
                limits[read.index(c)] = self.max_angle / abs(factors[c])
        layout = _RecordLayout(
            nodes=[self._rec_nodes[i][1] for i in read], read_cols=read, height=read.index(names.index("h_m")),
            time_col=names.index("time_s"), filled_surfaces=filled, rates=rates,
            rate_limits=[float(limits[c]) for c in rates], limits=limits)
        self._layouts[surfaces_from_histories] = layout
        return layout

    @staticmethod
    def _first_offence(buf: array, checked: int, layout: _RecordLayout, terrain_m: float) -> tuple[int, str] | None:
        """The first row of ``buf`` from row ``checked`` on whose state diverged (a rate or an angle
        beyond its limit, or anything not finite) or is below the terrain's elevation ``terrain_m``:
        (row, ``diverged``/``ground``)."""
        w = layout.width
        if len(buf) <= checked * w:
            return None
        a = np.frombuffer(buf[checked * w:]).reshape(-1, w)   # a copy: buf stays extendable
        bad = ~(np.abs(a) <= layout.limits).all(axis=1)   # (NaN and inf fail)
        hit = np.flatnonzero(bad | (a[:, layout.height] < terrain_m))
        if not hit.size:
            return None
        return checked + int(hit[0]), "diverged" if bad[hit[0]] else "ground"

    def _assemble(self, rows: np.ndarray, steps: np.ndarray, layout: _RecordLayout,
                  surf_hist: dict[str, np.ndarray], adots: list | None) -> np.ndarray:
        """The record of the recorded ``steps``, every channel of ``_rec_nodes`` in SI units."""
        rec = np.empty((rows.shape[0], len(self._rec_nodes)))
        rec[:, layout.read_cols] = rows
        rec[:, layout.time_col] = steps * self.dt
        for col, name in layout.filled_surfaces:
            rec[:, col] = surf_hist[name][steps] if name in surf_hist else 0.0
        rec *= self._factors
        if adots is not None:
            rec[:, self._adot_cols] = np.array(adots[:rows.shape[0]], float)
        return rec

    @staticmethod
    def _recorded_steps(x: np.ndarray, n_steps: int) -> np.ndarray:
        """Which steps a run must record to interpolate at ``x`` (times in steps)."""
        x = x[np.isfinite(x)]
        need = np.zeros(n_steps + 1, bool)
        need[[0, n_steps]] = True
        k = np.rint(x)
        on_grid = np.abs(x - k) < 1e-9 * np.maximum(1.0, np.abs(x))
        need[np.clip(k[on_grid], 0, n_steps).astype(int)] = True
        lo = np.floor(x[~on_grid]).astype(int)
        need[np.clip(lo, 0, n_steps)] = True
        need[np.clip(lo + 1, 0, n_steps)] = True
        return need

    def _interpolate(self, frame, t_grid, columns: dict[str, str], what: str) -> dict[str, np.ndarray]:
        """``frame``'s columns (a DataFrame or a mapping of arrays, ``time_s`` among them) at ``t_grid``."""
        if frame is None:
            return {}
        names = list(frame.columns) if isinstance(frame, pd.DataFrame) else list(frame)
        if "time_s" not in names:
            raise JSBSimError(f"{what}: no 'time_s' column")
        t = np.asarray(frame["time_s"], float)
        if np.any(np.diff(t) <= 0) or not np.all(np.isfinite(t)):
            raise JSBSimError(f"{what}: 'time_s' must be finite and strictly increasing")
        unknown = [c for c in names if c != "time_s" and c not in columns]
        if unknown:
            raise JSBSimError(f"{what}: unknown column(s) {', '.join(unknown)}; expected "
                              f"{', '.join(columns)}")
        out = {}
        for col, key in columns.items():
            if col in names:
                y = np.asarray(frame[col], float)
                bad = np.flatnonzero(~np.isfinite(y))
                if bad.size:
                    raise JSBSimError(f"{what}: column {col!r} not finite at row {bad[0]}")
                out[key] = np.interp(t_grid, t, y)
        return out

    def _record(self, rec: np.ndarray) -> tuple[pd.Index, np.ndarray]:
        """The recorded properties in the channels' units, the total forces as accelerations."""
        if self._columns is None:
            names = [ch for ch, _, _ in self._rec_nodes]
            keep = [i for i, n in enumerate(names) if not n.endswith("_total_lbf")]
            forces = [names.index(f"f{axis}_total_lbf") for axis in "xyz"]
            self._columns = (keep, forces, pd.Index([names[i] for i in keep] + ["ax_m_s2", "ay_m_s2", "az_m_s2"]),
                             names.index("time_s"))
        keep, forces, columns, t = self._columns
        out = np.empty((rec.shape[0], len(columns)))
        out[:, :len(keep)] = rec[:, keep]
        out[:, len(keep):] = rec[:, forces] * (LBF / (self._mass.get_double_value() * SLUG))
        out[:, keep.index(t)] = np.round(rec[:, t], 9)
        return columns, out

    def _data_meta(self) -> dict:
        return {"vehicle": self.vehicle.name, "aircraft": str(self.path), "coupling": self.coupling, "dt_s": self.dt}

    def _to_flightdata(self, rec: np.ndarray) -> FlightData:
        columns, out = self._record(rec)
        return FlightData(pd.DataFrame(out, columns=columns, copy=False), self._data_meta())

    def _diverged(self, rec: np.ndarray, k: int) -> None:
        """Raise for the state of step ``k``, the last row of ``rec`` (the rows before it: the
        partial record, whose last row is the last finite state recorded)."""
        names = [ch for ch, _, _ in self._rec_nodes]
        row = rec[-1]
        bad = [n for n, v in zip(names, row) if not np.isfinite(v)]
        rate = max(abs(row[c]) for c in self._rate_cols)
        if bad:
            what = f"{bad[0]} = nan"
        elif rate > self.max_rate or self.max_angle is None or self._angle_cols[0] is None:
            what = f"a body rate beyond {self.max_rate:g} rad/s"
        else:
            what = f"angle of attack or sideslip beyond {math.degrees(self.max_angle):g} deg"
        last = rec[-2]
        keys = ("time_s", "h_m", "mach", "alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s")
        state = ", ".join(f"{n}={last[names.index(n)]:.6g}" for n in keys)
        partial = self._to_flightdata(rec[:-1])
        raise SimulationError(f"simulation diverged at t = {k * self.dt:.4f} s ({what}); last finite "
                              f"state: {state}", partial, k * self.dt)

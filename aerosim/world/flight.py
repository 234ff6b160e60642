"""Fly a synthetic flight: truth vehicle in JSBSim, FCS in the loop, effects, sensors.

:func:`fly` builds the truth (parameters of :mod:`.truth`, mass properties with the vehicle
effects), feeds JSBSim's aerodynamics with :class:`.aero.TruthAero` through the zero-lag callback
coupling, closes the loops with :class:`.fcs.FlightControl` at the FCS rate, moves the surfaces
through the truth actuators (:mod:`.actuators`), applies winds, gusts and events, records the clean
states at the simulation rate and hands them to the sensors (:mod:`.sensors`); the hardships of
the test (:mod:`.hardships`: no GPS, a late start, a trim change...) change the mission and the
record, never the truth. The result is a
:class:`Flight`: the measured time series (what identification may read), its metadata, and the
truth (what only this package and the tests may read), each written to its own file.
"""

from __future__ import annotations

import dataclasses
import math
import tempfile
from collections import deque
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Callable, Mapping

import numpy as np
import pandas as pd

from ..aero import StructuredAeroModel
from ..errors import AerosimError
from ..fileio import atomic_write_json
from ..flightdata import FlightData
from ..jsbsim.build import write_aircraft
from ..jsbsim.simulator import Simulator, StepContext
from ..jsbsim.units import FT, LBF, PSF
from ..params import ParameterSet
from ..vehicle import Vehicle
from .actuators import Actuator, ActuatorModel
from .aero import TruthAero
from .effects import EffectSet
from .fcs import FlightControl, TrimTable
from .hardships import HardshipSet
from .missions import MISSIONS, mission_for
from .sensors import SensorSuite
from .truth import truth_parameters, world_base, world_base_path

SCENARIOS = tuple(MISSIONS) + ("multistep", "longitudinal")
FTB1 = Path(__file__).resolve().parents[2] / "aircraft" / "ftb1"
G0 = 9.80665

#: Clean channels recorded beyond the simulator's standard ones (the sensors need them).
EXTRA_CHANNELS = {
    "pdot_rad_s2": ("accelerations/pdot-rad_sec2", 1.0), "qdot_rad_s2": ("accelerations/qdot-rad_sec2", 1.0),
    "rdot_rad_s2": ("accelerations/rdot-rad_sec2", 1.0), "p_static_pa": ("atmosphere/P-psf", PSF),
    "vn_m_s": ("velocities/v-north-fps", FT), "ve_m_s": ("velocities/v-east-fps", FT),
    "vd_m_s": ("velocities/v-down-fps", FT),
}


@dataclass
class Flight:
    """A synthetic flight.

    Attributes
    ----------
    measured : FlightData — the sensor outputs, canonical channels (what a flight test gives)
    meta : dict — vehicle, scenario, sensor rates and noise, seed (public)
    truth : dict — truth parameters, effects, clean states (only aerosim.world and tests read it)
    clean : DataFrame — the clean states at the simulation rate
    """

    measured: FlightData
    meta: dict
    truth: dict
    clean: pd.DataFrame = field(repr=False)

    def write(self, out_dir) -> dict[str, Path]:
        """``flight.csv`` + ``flight.json`` (public) and ``truth/`` (truth.json, clean.csv)."""
        out = Path(out_dir)
        paths = {"flight": self.measured.to_csv(out / "flight.csv"),
                 "meta": atomic_write_json(out / "flight.json", self.meta),
                 "truth": atomic_write_json(out / "truth" / "truth.json", self.truth)}
        FlightData(self.clean.copy(), {}).to_csv(out / "truth" / "clean.csv")
        paths["clean"] = out / "truth" / "clean.csv"
        return paths


@lru_cache(maxsize=4)
def _trim_table(aircraft_dir: str, params_mtime: float) -> TrimTable:
    vehicle = Vehicle.load(aircraft_dir)
    model = StructuredAeroModel(world_base(aircraft_dir))
    return TrimTable(model, vehicle)


def truth_vehicle(vehicle: Vehicle, effects: EffectSet) -> Vehicle:
    """The vehicle's true mass properties under the ``cg_offset`` and ``mass_error`` effects."""
    v = vehicle
    if (e := effects.get("cg_offset")) is not None:
        v = dataclasses.replace(v, cg_m=v.cg_m + np.array([e["dx_m"], 0.0, e["dz_m"]]))
    if (e := effects.get("cg_slosh")) is not None:   # (the liquid at rest; it moves in flight: _Slosh)
        v = dataclasses.replace(v, cg_m=v.cg_m + np.array([e["dx_m"], 0.0, 0.0]))
    if (e := effects.get("mass_error")) is not None:
        k = e["ratio"]
        v = dataclasses.replace(v, mass_kg=v.mass_kg * k, ixx_kg_m2=v.ixx_kg_m2 * k,
                                iyy_kg_m2=v.iyy_kg_m2 * k, izz_kg_m2=v.izz_kg_m2 * k, ixz_kg_m2=v.ixz_kg_m2 * k)
    return v


def fly(scenario: str = "dtft1", effects=(), seed: int = 0, aircraft_dir=FTB1, dt: float = 0.005,
        rate_hz: float = 100.0, fcs_hz: float = 100.0, duration_s: float | None = None,
        noise: bool = True, excitation: Mapping[str, Callable[[float], float]] | None = None,
        hardships=()) -> Flight:
    """Fly ``scenario`` with ``effects`` (specs such as ``"wake_lag=4"``); sensors seeded by ``seed``.

    ``hardships``: conditions of the test and its record (:mod:`.hardships`, specs such as
    ``"late_start=20"``), which leave the truth as it is.

    ``excitation``: {surface: f(t) [rad]} added to that surface's actuator command, the flight-control
    loop closed around it (a flight-test excitation input, e.g. the one a diagnosis asks for)."""
    if scenario not in SCENARIOS:
        raise AerosimError(f"unknown scenario {scenario!r}; scenarios are {', '.join(SCENARIOS)}")
    aircraft_dir = Path(aircraft_dir)
    vehicle = Vehicle.load(aircraft_dir)
    params_path = world_base_path(aircraft_dir)
    truth = truth_parameters(ParameterSet.load(params_path), vehicle.name)
    fx = EffectSet.from_specs(effects)
    true_vehicle = truth_vehicle(vehicle, fx)
    # an open-loop manoeuvre starts from the trim the pilot finds on the real aircraft: the truth's
    mission = mission_for(scenario, fx, true_vehicle, StructuredAeroModel(truth))
    hard = HardshipSet.from_specs(hardships)
    mission = dataclasses.replace(mission, initial=hard.initial(mission.initial),
                                  commands=hard.commands(mission.commands))
    trim = _trim_table(str(aircraft_dir), params_path.stat().st_mtime)  # FCS designed on the base (.truth)
    duration = float(duration_s if duration_s is not None else mission.duration_s)

    with tempfile.TemporaryDirectory(prefix="aerosim-world-") as tmp:
        built = write_aircraft(true_vehicle, None, "callback", tmp, validate=False)
        aero = TruthAero(truth, fx, vehicle.length_m)
        sim = Simulator(built.path, true_vehicle, model=aero, dt=dt, check_load=False,
                        extra_channels=EXTRA_CHANNELS, max_rate_rad_s=10.0)
        aero.bind(sim._node)
        unknown = [n for n in (excitation or {}) if n not in {s.name for s in vehicle.surfaces}]
        if unknown:
            raise AerosimError(f"excitation: no surface {unknown[0]!r}; surfaces are "
                               f"{', '.join(s.name for s in vehicle.surfaces)}")
        loop = _Loop(sim, mission, vehicle, trim, fx, dt, fcs_hz, seed, excitation or {}, hardships=hard)
        result = sim.run(mission.initial, duration, surface_input="position", hook=loop)
    clean = result.data.frame
    if mission.thrust_n is not None:
        clean["thrust_n"] = [mission.thrust_n(t) for t in clean["time_s"]]
    if loop.ram:  # the sensors measure the rams; the flow saw the lagged or floating deflections
        rams = np.array([loop.ram[k] for k in range(len(clean))])
        for i, s in enumerate(true_vehicle.surfaces):
            clean[f"{s.name}_effective{s.channel[len(s.name):]}"] = clean[s.channel]
            clean[s.channel] = rams[:, i]
    if result.stop_reason != "end_time":
        raise AerosimError(f"{scenario}: the synthetic flight hit the ground at t = {clean['time_s'].iloc[-1]:.2f} s")
    suite = SensorSuite(vehicle, fx, seed, rate_hz, noise=noise)
    offset = loop.wind_ned(mission.initial["h_m"]) if loop.windy else (0.0, 0.0)
    measured = FlightData(hard.record(suite.measure(clean, ground_velocity_offset=offset).frame))
    meta = {
        "format": "aerosim.flight", "version": 1, "vehicle": vehicle.name, "scenario": scenario,
        "description": mission.description, "seed": int(seed), "rate_hz": rate_hz,
        "duration_s": duration, "events": mission.events, "sensors": suite.describe(),
        "hardships": hard.as_dict(),
        "channels": list(measured.frame.columns), "synthetic": True,
    }
    truth_doc = {
        "format": "aerosim.truth", "version": 1, "scenario": scenario, "seed": int(seed),
        "effects": fx.as_dict(), "hardships": hard.as_dict(), "parameters": truth.to_dict(),
        "vehicle": {"mass_kg": true_vehicle.mass_kg, "cg_m": true_vehicle.cg_m.tolist(),
                    "ixx_kg_m2": true_vehicle.ixx_kg_m2, "iyy_kg_m2": true_vehicle.iyy_kg_m2,
                    "izz_kg_m2": true_vehicle.izz_kg_m2, "ixz_kg_m2": true_vehicle.ixz_kg_m2},
        "simulation": {"dt_s": dt, "fcs_hz": fcs_hz, "coupling": "callback", "integrator": "ab4"},
        "sensor_biases": suite.biases,
    }
    return Flight(FlightData(measured.frame, {"source": f"synthetic {scenario} seed {seed}"}), meta,
                  truth_doc, clean)


def ramp_gust(t: float, g: dict) -> float:
    """The ``gust_ramp`` effect's vertical gust [m/s] at ``t``: a linear rise over ``rise_s``, the
    amplitude held for ``hold_s``, a linear fall over ``rise_s``."""
    x = t - g["start_s"]
    r, h = g["rise_s"], g["hold_s"]
    if x <= 0.0 or x >= 2 * r + h:
        return 0.0
    return g["amplitude_m_s"] * min(x / r, 1.0, (2 * r + h - x) / r)


class _Backlash:
    """Free play (a dead band of full width ``width``: the far side follows only once the ram has
    crossed it) then a second-order compliant linkage, from a ram position to the effective deflection."""

    def __init__(self, width: float, omega: float, zeta: float, dt: float):
        self.half, self.w, self.z, self.dt = 0.5 * width, omega, zeta, dt
        self.play = self.y = self.yd = None

    def step(self, x: float, advance: bool) -> float:
        if self.y is None:
            self.play, self.y, self.yd = x, x, 0.0
        if advance:
            self.play = min(max(self.play, x - self.half), x + self.half)
            n = max(1, int(math.ceil(self.dt / 5e-4)))
            h = self.dt / n
            for _ in range(n):
                self.yd += h * (self.w * self.w * (self.play - self.y) - 2.0 * self.z * self.w * self.yd)
                self.y += h * self.yd
        return self.y


class _Slosh:
    """The ``cg_slosh`` effect's liquid ballast: a share ``slosh_fraction`` of the mass on a damped
    spring along body x, pushed by the specific force, xi'' + 2 zeta w xi' + w^2 xi = -f_x (xi
    forward). The vehicle's CG moves forward by fraction xi; JSBSim keeps its CG where the mass
    properties put it, so the hook adds the moment the aerodynamic force has about the moved CG,
    M_y = fraction xi F_z (the liquid's own reaction force along x, fraction xi'' m, is left out)."""

    def __init__(self, e: dict, mass_kg: float, dt: float):
        self.fraction, self.w, self.z, self.mass, self.dt = e["slosh_fraction"], 2 * math.pi * e["freq_hz"], e["zeta"], mass_kg, dt
        self.xi = self.xid = 0.0

    def step(self, fx_n: float) -> None:
        """Advance one time step under the body-x force ``fx_n`` [N] (all but gravity)."""
        n = max(1, int(math.ceil(self.dt / 5e-4)))
        h, f = self.dt / n, fx_n / self.mass
        for _ in range(n):
            self.xid += h * (-f - self.w * self.w * self.xi - 2.0 * self.z * self.w * self.xid)
            self.xi += h * self.xid

    @property
    def cg_forward_m(self) -> float:
        return self.fraction * self.xi


def drogue_force(t: float, d: dict) -> float:
    """The ``drogue_snatch`` effect's pull [N] at ``t``: (t/t_i)^2 of the shock's peak while the
    canopy inflates, then the peak decaying to the steady drag, nothing after the cut."""
    x = t - d["start_s"]
    if x <= 0.0 or x >= d["duration_s"]:
        return 0.0
    peak = d["snatch"] * d["force_n"]
    if x < d["inflation_s"]:
        return peak * (x / d["inflation_s"]) ** 2
    return d["force_n"] + (peak - d["force_n"]) * math.exp(-(x - d["inflation_s"]) / d["decay_s"])


class _Linkage:
    """Transport delay then first-order lag from a ram position to the effective deflection."""

    def __init__(self, delay_s: float, tau_s: float, dt: float):
        self.queue = deque([0.0] * max(int(round(delay_s / dt)), 0))
        self.a = dt / (tau_s + dt) if tau_s > 0 else 1.0
        self.y = None

    def step(self, x: float, advance: bool) -> float:
        if self.y is None:
            self.queue = deque([x] * len(self.queue))
            self.y = x
        if advance:
            self.queue.append(x)
            u = self.queue.popleft()
            self.y += self.a * (u - self.y)
        return self.y


def wind_ned(fx: EffectSet, h_m: float) -> tuple[float, float]:
    """The wind's (north, east) [m/s] at altitude ``h_m``: the ``wind`` effect's linear shear, or
    the ``wind_jet`` effect's layer (Gaussian in altitude)."""
    if (w := fx.get("wind_jet")) is not None:
        core = math.exp(-0.5 * ((h_m - w["altitude_m"]) / w["width_m"]) ** 2)
        speed = w["background_m_s"] + (w["speed_m_s"] - w["background_m_s"]) * core
    else:
        w = fx.get("wind")
        x = min(max((h_m - 8000.0) / 12000.0, 0.0), 1.2)
        speed = w["speed_8km_m_s"] + (w["speed_m_s"] - w["speed_8km_m_s"]) * x
    frm = math.radians(w["from_deg"])
    return -speed * math.cos(frm), -speed * math.sin(frm)


class _Loop:
    """The closed loop, called by the simulator before every step (see StepContext)."""

    def __init__(self, sim: Simulator, mission, vehicle: Vehicle, trim: TrimTable, fx: EffectSet,
                 dt: float, fcs_hz: float, seed: int, excitation: Mapping[str, Callable[[float], float]],
                 hardships: HardshipSet | None = None):
        self.mission, self.dt, self.vehicle = mission, dt, vehicle
        self.excitation = [([s.name for s in vehicle.surfaces].index(n), f) for n, f in excitation.items()]
        self.fcs = FlightControl(trim)
        self.every = max(1, int(round(1.0 / (fcs_hz * dt))))
        names = [s.name for s in vehicle.surfaces]
        W = np.array([[vehicle.mixing.get(c, {}).get(n, 0.0) for n in names] for c in ("de", "da", "dr")])
        self.unmix = np.linalg.pinv(W)
        self.names = names
        act = fx.get("actuator")
        self.actuators = []
        for s in vehicle.surfaces:
            m = ActuatorModel.nominal(s)
            if act is not None:
                m = dataclasses.replace(m, omega_rad_s=act["omega_rad_s"], zeta=act["zeta"], delay_s=act["delay_s"],
                                        rate_limit_rad_s=math.radians(act["rate_limit_deg_s"]))
            self.actuators.append(Actuator(m, dt))
        self.commands = np.zeros(len(names))
        self.fx = fx
        lag, play = fx.get("surface_lag"), fx.get("surface_backlash")
        if lag is not None and play is not None:
            raise AerosimError("surface_lag and surface_backlash are two forms of one linkage: give one")
        self.linkage = [_Linkage(lag["delay_s"], lag["tau_s"], dt) for _ in names] if lag is not None else None
        if play is not None:
            self.linkage = [_Backlash(math.radians(play["free_play_deg"]), play["omega_rad_s"], play["zeta"], dt)
                            for _ in names]
        self.slosh = _Slosh(fx.get("cg_slosh"), vehicle.mass_kg, dt) if "cg_slosh" in fx else None
        if "wind" in fx and "wind_jet" in fx:
            raise AerosimError("wind and wind_jet are two forms of one wind: give one")
        self.windy = "wind" in fx or "wind_jet" in fx
        self.float = fx.get("surface_float")
        self.floats = [n.startswith(("elevon", "elevator")) for n in names]
        self.ram: dict[int, list[float]] = {}
        self.seed = seed
        self.hardships = hardships or HardshipSet()
        self.lateral_hold_from = self.hardships.lateral_hold_from()   # the lateral loops open then, the surfaces held
        self.lateral_held: tuple[float, float] | None = None

    def __call__(self, ctx: StepContext) -> None:
        if ctx.k == 0:
            self._environment_start(ctx)
        if ctx.k % self.every == 0:
            self._fcs(ctx)
        positions = [act.step(u) if ctx.k > 0 else act.x for act, u in zip(self.actuators, self.commands)]
        if self.linkage is not None or self.float is not None:   # the position sensors read the rams
            self.ram[ctx.k] = positions
        if self.linkage is not None:
            positions = [lk.step(x, ctx.k > 0) for lk, x in zip(self.linkage, positions)]
        if self.float is not None and ctx.k > 0:   # compliant linkages give under the hinge moments
            f = self.float
            load = ctx.get("aero/qbar-psf") * PSF / f["qbar_ref_pa"]
            alpha = ctx.get("aero/alpha-rad")
            positions = [x - load * (f["per_deflection"] * x + f["per_alpha_rad"] * alpha) if floats else x
                         for x, floats in zip(positions, self.floats)]
        for name, x in zip(self.names, positions):
            ctx.surface(name, x)
        self._events(ctx)

    def _fcs(self, ctx: StepContext) -> None:
        t = ctx.t
        cmd = self.mission.commands(t)
        nz = -ctx.get("forces/fbz-total-lbs") / max(ctx.get("inertia/weight-lbs"), 1e-9)
        de, da, dr = self.fcs.update(
            self.dt * self.every, cmd, ctx.get("velocities/mach"), ctx.get("aero/qbar-psf") * PSF,
            ctx.get("aero/alpha-rad"), ctx.get("aero/beta-rad"), ctx.get("velocities/p-rad_sec"),
            ctx.get("velocities/q-rad_sec"), ctx.get("velocities/r-rad_sec"), ctx.get("attitude/phi-rad"), nz,
            ctx.get("attitude/theta-rad"))
        if self.lateral_hold_from is not None and t >= self.lateral_hold_from and cmd.engaged:
            if self.lateral_held is None:
                self.lateral_held = (da, dr)
            da, dr = self.lateral_held
        self.commands = self.unmix @ np.array([de, da, dr])
        for name, x in cmd.inputs:  # additional inputs: commanded directly, outside the mixing
            self.commands[self.names.index(name)] = x
        for i, f in self.excitation:
            self.commands[i] += f(t)

    def _environment_start(self, ctx: StepContext) -> None:
        if self.windy:
            self._wind(ctx)
        if (tb := self.fx.get("turbulence")) is not None:
            ctx.set("simulation/randomseed", float(self.seed))
            ctx.set("atmosphere/turb-type", 3.0)
            ctx.set("atmosphere/turbulence/milspec/severity", tb["severity"])
            ctx.set("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", tb["wind20ft_m_s"] / FT)

    def wind_ned(self, h_m: float) -> tuple[float, float]:
        return wind_ned(self.fx, h_m)

    def _wind(self, ctx: StepContext) -> None:
        # JSBSim flies in the frame of the air at release (the vehicle drifts with it on the
        # balloon): its wind is W(h) - W(h0), and the sensors add W(h0) back to the ground speeds.
        # A uniform wind changes no air-relative motion, so this is exact but for Earth rotation.
        h = ctx.get("position/h-sl-meters") if ctx.k > 0 else self.mission.initial["h_m"]
        n, e = self.wind_ned(h)
        n0, e0 = self.wind_ned(self.mission.initial["h_m"])
        ctx.set("atmosphere/wind-north-fps", (n - n0) / FT)
        ctx.set("atmosphere/wind-east-fps", (e - e0) / FT)

    def _events(self, ctx: StepContext) -> None:
        t = ctx.t
        if self.windy and ctx.k > 0:
            self._wind(ctx)
        if (g := self.fx.get("gust")) is not None:
            x = (t - g["start_s"]) / g["length_s"]
            w = 0.5 * g["amplitude_m_s"] * (1.0 - math.cos(2.0 * math.pi * x)) if 0.0 <= x <= 1.0 else 0.0
            ctx.set("atmosphere/gust-down-fps", w / FT)
        if (g := self.fx.get("gust_ramp")) is not None:
            ctx.set("atmosphere/gust-down-fps", ramp_gust(t, g) / FT)
        if self.lateral_hold_from is not None:
            ctx.set("atmosphere/gust-east-fps", self.hardships.side_gust(t) / FT)
        loads = {}
        if self.mission.thrust_n is not None:
            loads = {k: float(v) for k, v in self.vehicle.thrust_loads(self.mission.thrust_n(t)).items()}
        if (pc := self.fx.get("parachute")) is not None:
            t0, d, r = pc["start_s"], pc["duration_s"], pc["ramp_s"]
            if t < t0 or t > t0 + d + 2 * r:
                f = 0.0
            elif t < t0 + r:
                f = (t - t0) / r
            elif t <= t0 + r + d:
                f = 1.0
            else:
                f = (t0 + 2 * r + d - t) / r
            loads["fx_n"] = loads.get("fx_n", 0.0) - pc["force_n"] * f
        if (d := self.fx.get("drogue_snatch")) is not None and (pull := drogue_force(t, d)) > 0.0:
            # against the airflow, from a point arm_m aft of the CG: body (-cos a cos b, -sin b, -sin a cos b)
            a, b = ctx.get("aero/alpha-rad"), ctx.get("aero/beta-rad")
            fx, fy, fz = (-pull * math.cos(a) * math.cos(b), -pull * math.sin(b), -pull * math.sin(a) * math.cos(b))
            loads["fx_n"] = loads.get("fx_n", 0.0) + fx
            loads["fy_n"] = loads.get("fy_n", 0.0) + fy
            loads["fz_n"] = loads.get("fz_n", 0.0) + fz
            # r = (-arm, 0, 0): M = r x F = (0, arm fz, -arm fy)
            loads["my_nm"] = loads.get("my_nm", 0.0) + d["arm_m"] * fz
            loads["mz_nm"] = loads.get("mz_nm", 0.0) - d["arm_m"] * fy
        if self.slosh is not None:
            if ctx.k > 0:
                self.slosh.step(ctx.get("forces/fbx-total-lbs") * LBF)
            loads["my_nm"] = loads.get("my_nm", 0.0) + self.slosh.cg_forward_m * ctx.get("forces/fbz-aero-lbs") * LBF
        if loads:
            ctx.external(**loads)




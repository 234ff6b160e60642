"""The replay the diagnosis runs many times: one aircraft file, restart windows, a residual vector.

:class:`GapReplay` builds the tabulated aircraft of the parameter set once and replays the flight in
restart windows (each from the step-1 reconstruction's state at its start, driven by the measured
surfaces, as :func:`aerosim.replay.replay`), with an :class:`Augmentation` — the way a candidate
effect changes the chain: the surface inputs, a per-step hook (loads, winds), external loads, or the
simulated outputs as the sensors would see them. Windows an augmentation leaves untouched reuse the
base run, and an augmentation of the outputs alone needs no new simulation at all.

The residual vector stacks, per window and channel, (simulated - measured) / scale at the measured
times (decimated to ``rate_hz``); each row carries its time, window and channel, which is what the
cross-validation folds and the per-channel figures select on.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..errors import AerosimError, JSBSimError
from ..flightdata import FlightData
from ..jsbsim.build import write_aircraft
from ..jsbsim.simulator import SimulationError, Simulator, StepContext
from ..jsbsim.units import FT, PSF
from ..jsbsim.xmlwriter import ALPHA_EDGE, ALPHA_LAG_PREVIOUS, COEFF_PROPS, CONTROL_PROPS, INCREMENT_PARAMETERS, increment_prop
from ..params import ParameterSet
from ..replay import _EXTRA, REPLAY_RECORD, SensorView, check_flight, initial_state, shifted, thrust_loads
from ..vehicle import Vehicle

#: Channels the diagnosis compares, with the display factor and unit.
GAP_CHANNELS = {"alpha_rad": (180 / np.pi, "deg"), "beta_rad": (180 / np.pi, "deg"),
                "p_rad_s": (180 / np.pi, "deg/s"), "q_rad_s": (180 / np.pi, "deg/s"),
                "r_rad_s": (180 / np.pi, "deg/s"), "phi_rad": (180 / np.pi, "deg"),
                "theta_rad": (180 / np.pi, "deg"), "psi_rad": (180 / np.pi, "deg"), "ax_m_s2": (1.0, "m/s^2"),
                "ay_m_s2": (1.0, "m/s^2"),
                "az_m_s2": (1.0, "m/s^2"), "mach": (1.0, "-")}


_PROPS = {"alpha": "aero/alpha-rad", "beta": "aero/beta-rad", "mach": "velocities/mach",
          "qbar_psf": "aero/qbar-psf", "vt_fps": "velocities/vt-fps", "adot": "aero/alphadot-rad_sec",
          "bdot": "aero/betadot-rad_sec", "h_m": "position/h-sl-meters", "p": "velocities/p-rad_sec",
          "q": "velocities/q-rad_sec", "r": "velocities/r-rad_sec",
          **{c: p for c, p in COEFF_PROPS.items()}, **{c: p for c, p in CONTROL_PROPS.items()}}


#: Wind and gust properties a hook may set, reset before every window.
_CALM = ("atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "atmosphere/wind-down-fps",
         "atmosphere/gust-north-fps", "atmosphere/gust-east-fps", "atmosphere/gust-down-fps")


@dataclass
class Augmentation:
    """How a hypothesis changes the replay. Every part is optional.

    surfaces : f(frame) -> frame — the measured surface positions (absolute ``time_s``) to the
        effective deflections the simulation is driven with
    hook : f(t0) -> (StepContext -> None) — a fresh step hook for the window starting at t0
    external : f(t0, t1) -> DataFrame | None — external body loads for the window, time from t0
    outputs : f(frame) -> frame — simulated channels (absolute ``time_s``) to what the sensors see
    windows : f(t0, t1) -> bool — whether the window is changed at all (default: every window)
    increments : {(coefficient, state): gain} — coefficient increments linear in the states of
        :data:`aerosim.jsbsim.xmlwriter.INCREMENT_STATES`, evaluated by JSBSim within the step as the
        model's own terms are (no per-step Python: the cheap way for a linear hypothesis); the
        :class:`GapReplay` must have been built with those keys
    properties : {property: value} — run-time parameters of derived increment states
        (:data:`aerosim.jsbsim.xmlwriter.INCREMENT_PARAMETERS`, e.g. the centre and width of a Gaussian
        of Mach), set for the run; the others keep the values the aircraft was loaded with
    """

    surfaces: Callable[[pd.DataFrame], pd.DataFrame] | None = None
    hook: Callable[[float], Callable[[StepContext], None]] | None = None
    external: Callable[[float, float], pd.DataFrame | None] | None = None
    outputs: Callable[[pd.DataFrame], pd.DataFrame] | None = None
    windows: Callable[[float, float], bool] | None = None
    increments: dict[tuple[str, str], float] | None = None
    properties: dict[str, float] | None = None

    @property
    def simulates(self) -> bool:
        return (self.surfaces is not None or self.hook is not None or self.external is not None
                or bool(self.increments) or bool(self.properties))


class _Loads:
    """A step context whose external loads add up over several hooks (the last would win).

    The step's ``k``, ``t`` and ``sim`` are plain slots (a hook reads them every step); the
    context's other methods pass through."""

    __slots__ = ("ctx", "loads", "k", "t", "sim")

    def __init__(self, ctx):
        self.ctx, self.loads, self.k, self.t, self.sim = ctx, {}, ctx.k, ctx.t, ctx.sim

    def __getattr__(self, name):
        return getattr(self.ctx, name)

    def external(self, **loads: float) -> None:
        for k, v in loads.items():
            self.loads[k] = self.loads.get(k, 0.0) + v

    def body_loads(self, fx: float, fy: float, fz: float, mx: float, my: float, mz: float) -> None:
        """:meth:`external` of all six components, without the keyword packing (every step)."""
        d = self.loads
        g = d.get
        d["fx_n"], d["fy_n"], d["fz_n"] = g("fx_n", 0.0) + fx, g("fy_n", 0.0) + fy, g("fz_n", 0.0) + fz
        d["mx_nm"], d["my_nm"], d["mz_nm"] = g("mx_nm", 0.0) + mx, g("my_nm", 0.0) + my, g("mz_nm", 0.0) + mz


def _with_loads(hook, external: pd.DataFrame):
    """``hook`` plus prescribed external loads (time from the window start), added per step.

    The loads are interpolated once onto the simulator's step times ``k dt`` (the times a step
    sees), not once per step."""
    te = external["time_s"].to_numpy()
    cols = {c: external[c].to_numpy() for c in external.columns if c != "time_s"}
    grid: dict[str, list[float]] = {}

    def step(ctx):
        if not grid:
            dt = ctx.sim.dt
            k = np.arange(int(te[-1] / dt) + 3)
            grid.update({c: np.interp(k * dt, te, y).tolist() for c, y in cols.items()})
        acc = _Loads(ctx)
        hook(acc)
        k = ctx.k
        for c, y in grid.items():
            v = y[k] if k < len(y) else y[-1]
            acc.loads[c] = acc.loads.get(c, 0.0) + v
        ctx.external(**acc.loads)
    return step


def compose(augs: list[Augmentation]) -> Augmentation:
    """Several augmentations at once (inputs chained, hooks and loads combined, outputs chained)."""
    augs = [a for a in augs if a is not None]
    if not augs:
        return Augmentation()
    if len(augs) == 1:
        return augs[0]
    increments: dict[tuple[str, str], float] = {}
    properties: dict[str, float] = {}
    for a in augs:
        for k, g in (a.increments or {}).items():
            increments[k] = increments.get(k, 0.0) + g
        for k, x in (a.properties or {}).items():
            if k in properties and properties[k] != x:
                raise AerosimError(f"augmentations set the run-time parameter {k} to {properties[k]:g} and {x:g}")
            properties[k] = x
    surf = [a.surfaces for a in augs if a.surfaces]
    hooks = [a.hook for a in augs if a.hook]
    ext = [a.external for a in augs if a.external]
    outs = [a.outputs for a in augs if a.outputs]
    wins = [a for a in augs if a.simulates]

    def surfaces(frame):
        for f in surf:
            frame = f(frame)
        return frame

    def hook(t0):
        made = [h(t0) for h in hooks]

        def step(ctx):
            acc = _Loads(ctx)
            for h in made:
                h(acc)
            if acc.loads:
                ctx.external(**acc.loads)
        return step

    def external(t0, t1):
        parts = [e(t0, t1) for e in ext]
        parts = [p for p in parts if p is not None]
        if not parts:
            return None
        grid = np.unique(np.concatenate([p["time_s"].to_numpy() for p in parts]))
        out = pd.DataFrame({"time_s": grid})
        for p in parts:
            for c in p.columns.drop("time_s"):
                out[c] = out.get(c, 0.0) + np.interp(grid, p["time_s"], p[c])
        return out

    def outputs(frame):
        for f in outs:
            frame = f(frame)
        return frame

    def windows(t0, t1):
        return any(a.windows is None or a.windows(t0, t1) for a in wins)

    return Augmentation(surfaces if surf else None, hook if hooks else None, external if ext else None,
                        outputs if outs else None, windows if wins else None, increments or None, properties or None)


_ALWAYS = ("alpha", "beta", "qbar_psf", "vt_fps")


def coefficient_hook(vehicle: Vehicle, make_delta: Callable[[], Callable[[dict, float], tuple]],
                     needs: tuple[str, ...] = ()) -> Callable:
    """A hook factory applying coefficient increments (dCD, dCS, dCL, dCl, dCm, dCn) as loads (the
    moments with the vehicle length as for the model's own, Eq. 9).

    ``make_delta()`` gives a fresh (stateful) increment function per window; it is called with the
    state (alpha, beta, qbar_pa, vt_m_s and the ``needs`` of :data:`_PROPS`) and the time step.
    """
    S, L = vehicle.area_m2, vehicle.length_m
    keys = tuple(dict.fromkeys(_ALWAYS + tuple(needs)))
    unknown = [k for k in keys if k not in _PROPS]
    if unknown:
        raise AerosimError(f"coefficient hook: unknown state(s) {', '.join(unknown)}")
    nodes: dict[int, list] = {}

    def factory(t0):
        delta = make_delta()

        def hook(ctx):
            if ctx.k == 0:
                return
            sim = ctx.sim
            getters = nodes.get(id(sim))
            if getters is None:
                getters = nodes[id(sim)] = [sim._node(_PROPS[k]).get_double_value for k in keys]
            s = dict(zip(keys, [g() for g in getters]))
            s["qbar_pa"] = s["qbar_psf"] * PSF
            s["vt_m_s"] = max(s["vt_fps"] * FT, 1.0)
            dCD, dCS, dCL, dCl, dCm, dCn = delta(s, sim.dt)
            ca, sa, cb, sb = math.cos(s["alpha"]), math.sin(s["alpha"]), math.cos(s["beta"]), math.sin(s["beta"])
            qs = s["qbar_pa"] * S
            fx = -qs * (ca * cb * dCD - ca * sb * dCS - sa * dCL)
            fy = -qs * (sb * dCD + cb * dCS)
            fz = -qs * (sa * cb * dCD - sa * sb * dCS + ca * dCL)
            ctx.body_loads(fx, fy, fz, qs * L * dCl, qs * L * dCm, qs * L * dCn)

        return hook

    return factory


@dataclass
class ReplayOutputs:
    """Simulated channels at the measured (decimated) times, one ``{channel: array}`` per window
    (``time_s`` among them: plain arrays, since a diagnosis builds thousands of these)."""

    frames: list[dict[str, np.ndarray]]
    diverged: list[float] = field(default_factory=list)  # window starts that left the envelope

    def frame(self) -> pd.DataFrame:
        return pd.concat([pd.DataFrame(f) for f in self.frames], ignore_index=True)


def _add_loads(a: pd.DataFrame | None, b: pd.DataFrame | None) -> pd.DataFrame | None:
    """The sum of two external-load histories (``time_s`` + load columns), on ``b``'s times."""
    if a is None or b is None:
        return b if a is None else a
    out = b.copy()
    for c in a.columns:
        if c != "time_s":
            out[c] = out.get(c, 0.0) + np.interp(out["time_s"], a["time_s"], a[c])
    return out


class GapReplay:
    """Windowed replays of one flight with one parameter set, under augmentations."""

    def __init__(self, flight: FlightData, vehicle: Vehicle, params: ParameterSet, start: float, end: float,
                 reconstruction: pd.DataFrame, window_s: float = 4.0, dt: float = 1.0 / 120.0,
                 rate_hz: float = 20.0, channels=tuple(GAP_CHANNELS), increments=()):
        self.vehicle, self.params = vehicle, params
        self.part = check_flight(flight, vehicle, start, end)
        self.reconstruction = reconstruction
        self.channels = [c for c in channels if c in self.part.columns]
        self.surf_cols = [s.channel for s in vehicle.surfaces]
        self.thrust = thrust_loads(self.part, vehicle)
        edges = np.arange(start, end - 0.5 * window_s + 1e-9, window_s)
        self.windows = [(float(a), float(min(a + window_s, end)) if i < len(edges) - 1 else float(end))
                        for i, a in enumerate(edges)]
        t = self.part["time_s"].to_numpy()
        step = max(int(round(1.0 / (rate_hz * np.median(np.diff(t))))), 1)
        self.times = [t[(t >= a - 1e-9) & (t <= b + 1e-9)][::step] for a, b in self.windows]
        self.measured = [pd.DataFrame({c: np.interp(tw, t, self.part[c]) for c in self.channels}) for tw in self.times]
        self.ics = [initial_state(self.part, a, vehicle, reconstruction) for a, _ in self.windows]
        surfaces = self.part[["time_s"] + self.surf_cols]
        self._surfaces = [self._from(surfaces, a) for a, _ in self.windows]
        self._thrust = [shifted(self.thrust, a) for a, _ in self.windows]
        self.view = SensorView.of(vehicle)
        self._tmp = tempfile.TemporaryDirectory(prefix="aerosim-gap-")
        self.dt = dt
        self.increments = tuple(dict.fromkeys(tuple(k) for k in increments))
        self._path = write_aircraft(vehicle, params, "tabulated", self._tmp.name, increments=self.increments).path
        self.reload()
        self.runs = 0
        self.steps = 0          # JSBSim steps of all its runs (the unit of the diagnosis' cost)
        self.base_aug = Augmentation()
        self.base_raw = self._simulate(Augmentation())
        self.base = self.base_raw
        rows = [(w, c, self.times[w]) for w in range(len(self.times)) for c in self.channels]
        self.row_time = np.concatenate([tw for _, _, tw in rows])
        self.row_window = np.concatenate([np.full(tw.size, w) for w, _, tw in rows])
        self.row_channel = np.concatenate([np.full(tw.size, c, dtype=object) for _, c, tw in rows])
        self.meas_vector = np.concatenate([self.measured[w][c].to_numpy() for w, c, _ in rows])
        self._rows = rows
        self._heading = self.row_channel == "psi_rad"
        self.sigma_parameters = self._parameter_sigma(flight)
        self.noise = {c: max((s.noise.get(c, 0.0) for s in vehicle.sensors), default=0.0) for c in self.channels}
        self._set_scale()

    def _set_scale(self) -> None:
        """Each channel's residual scale: the base replay's RMS (at least the sensor noise)."""
        raw = self.vector(self.base, scale=False)
        self.scale = {}
        for c in self.channels:
            sel = self.row_channel == c
            self.scale[c] = max(float(np.sqrt(np.nanmean(raw[sel] ** 2))), self.noise[c], 1e-9)
        self.row_scale = np.array([self.scale[c] for c in self.row_channel])

    def set_base(self, aug: Augmentation) -> None:
        """Make ``aug`` part of the base model (a correction or an accepted effect); rescale."""
        self.base_aug = aug
        self.base_raw = self._simulate(aug) if aug.simulates else self._simulate(Augmentation())
        self.base = self._post(self.base_raw, None)
        self._set_scale()

    def _parameter_sigma(self, flight: FlightData) -> np.ndarray:
        """Per residual row, the 1 sigma of the replay that the parameters' uncertainty explains.

        The coefficients' 1 sigma along the flight (Eq. 16 Jacobian times the parameter std, the
        parameters taken independent) is taken constant over each window, and carried to the
        channels by the replay's response to a unit increment of each coefficient.
        """
        from ..aero import StructuredAeroModel
        from ..catalog import COEFFICIENTS
        from ..ident.postflight import aero_states
        from ..ident.reconstruction import Reconstruction

        model = StructuredAeroModel(self.params)
        names = [n for n, sd in zip(self.params.names(), self.params.std.ravel()) if sd > 0]
        std = np.array([self.params.std.ravel()[i] for i, sd in enumerate(self.params.std.ravel()) if sd > 0])
        a0, b1 = self.windows[0][0], self.windows[-1][1]
        state, _, _, t = aero_states(Reconstruction(self.reconstruction, 0.0, 0), flight, self.vehicle, a0, b1)
        jac = model.jacobian(state, names)
        sig_c = np.zeros((t.size, len(COEFFICIENTS)))
        for k, c in enumerate(COEFFICIENTS):
            J, cn = jac.of(c)
            if cn:
                sd = np.array([std[names.index(n)] for n in cn])
                sig_c[:, k] = np.sqrt(np.sum((J * sd) ** 2, axis=1))
        per_window = np.array([np.sqrt(np.mean(sig_c[(t >= a) & (t <= b)] ** 2, axis=0)) for a, b in self.windows])
        var = np.zeros(self.row_time.size)
        unit = 1e-3
        for k in range(len(COEFFICIENTS)):
            if not np.any(per_window[:, k] > 0):
                continue
            inc = [0.0] * 6
            inc[k] = unit
            aug = Augmentation(hook=coefficient_hook(self.vehicle, lambda inc=inc: (lambda s, dt: inc)))  # noqa: B023
            dy = (self.vector(self._simulate(aug), scale=False) - self.vector(self.base_raw, scale=False)) / unit
            var += np.nan_to_num(dy * per_window[self.row_window, k]) ** 2
        return np.sqrt(var)

    def close(self):
        self._tmp.cleanup()

    def reload(self) -> None:
        """Load the aircraft afresh. A loaded JSBSim aircraft keeps 1e-12-sized traces of its earlier
        runs, which a fit's finite differences amplify: a candidate fitted on a fresh one gets the
        same answer in whichever process, forked or on a Dask worker, it runs."""
        self.sim = Simulator(self._path, self.vehicle, dt=self.dt, check_load=False, extra_channels=_EXTRA,
                             max_rate_rad_s=5.0, record=REPLAY_RECORD)
        self._increment_nodes = {k: self.sim._node(increment_prop(*k)) for k in self.increments}
        declared = {st for _, st in self.increments}
        edge = self.params.envelope.get("alpha_deg")   # alpha_above's edge: the identified range's top
        loaded = {**{p: x for p, (_, x) in INCREMENT_PARAMETERS.items()},
                  **({ALPHA_EDGE: math.radians(edge[1])} if edge is not None else {})}
        self._parameter_nodes = {p: (self.sim._node(p), loaded[p]) for p, (state, _) in INCREMENT_PARAMETERS.items()
                                 if state in declared}
        self._alpha_lag = self.sim._node(ALPHA_LAG_PREVIOUS) if "alpha_lag" in declared else None

    def __getstate__(self) -> dict:
        """Pickled (for a Dask worker) with the aircraft file's text instead of the loaded aircraft;
        the base run, scales and folds travel as computed, not recomputed."""
        state = {k: v for k, v in self.__dict__.items() if k not in ("sim", "_tmp", "_increment_nodes",
                                                                      "_parameter_nodes", "_alpha_lag")}
        state["_path"] = (self._path.name, self._path.read_text(encoding="utf-8"))
        return state

    def __setstate__(self, state: dict) -> None:
        name, text = state.pop("_path")
        self.__dict__.update(state)
        self._tmp = tempfile.TemporaryDirectory(prefix="aerosim-gap-")
        self._path = Path(self._tmp.name) / name
        self._path.write_text(text, encoding="utf-8")
        self.reload()

    # ------------------------------------------------------------------ simulation
    @staticmethod
    def _from(frame: pd.DataFrame, a: float) -> dict[str, np.ndarray]:
        """A surface history's rows from ``a`` on, its times counted from ``a``."""
        t = frame["time_s"].to_numpy() - a
        sel = t >= -1e-9
        return {"time_s": t[sel], **{c: frame[c].to_numpy()[sel] for c in frame.columns if c != "time_s"}}

    def _simulate(self, aug: Augmentation, changed=None) -> ReplayOutputs:
        """Raw simulated channels; windows ``changed`` says are untouched reuse the base run."""
        gains = aug.increments or {}
        missing = [k for k in gains if k not in self._increment_nodes]
        if missing:
            raise AerosimError(f"diagnosis replay: increment(s) {missing} not in its aircraft (GapReplay(increments=...) "
                               f"has {list(self._increment_nodes)})")
        for key, node in self._increment_nodes.items():
            node.set_double_value(gains.get(key, 0.0))
        values = aug.properties or {}
        unknown = [p for p in values if p not in self._parameter_nodes]
        if unknown:
            raise AerosimError(f"diagnosis replay: run-time parameter(s) {unknown} not in its aircraft")
        for prop, (node, default) in self._parameter_nodes.items():
            node.set_double_value(values.get(prop, default))
        windowed = self._surfaces
        if aug.surfaces is not None:
            surfaces = aug.surfaces(self.part[["time_s"] + self.surf_cols].copy())
            windowed = [self._from(surfaces, a) for a, _ in self.windows]
        frames, diverged = [], []
        for w, (a, b) in enumerate(self.windows):
            if changed is not None and not changed(a, b):
                frames.append(self.base_raw.frames[w])
                continue
            s = windowed[w]
            for prop in _CALM:  # what a hook set in the previous run must not carry over
                self.sim.fdm[prop] = 0.0
            if self._alpha_lag is not None:   # the lagged alpha starts settled
                self._alpha_lag.set_double_value(self.ics[w]["alpha_rad"])
            ext = _add_loads(aug.external(a, b) if aug.external is not None else None, self._thrust[w])

            def make_hook(a=a, ext=ext):
                hook = aug.hook(a) if aug.hook is not None else None
                if hook is not None and ext is not None:  # a hook's loads override the histories: add them
                    return _with_loads(hook, ext)
                return hook

            hook = make_hook()
            if aug.hook is not None:
                ext = None
            try:
                try:
                    res = self.sim.run(self.ics[w], b - a, s, surface_input="position", external=ext, hook=hook,
                                       record_times=self.times[w] - a)
                except JSBSimError as exc:
                    if "after run_ic" not in str(exc):
                        raise
                    # run_ic converges alpha-dot from the previous run's state: once more from this one
                    hook = make_hook()
                    res = self.sim.run(self.ics[w], b - a, s, surface_input="position", external=ext, hook=hook,
                                       record_times=self.times[w] - a)
                sim, steps = res.channels(), res.steps
            except SimulationError as exc:
                sim = exc.partial.frame if exc.partial is not None and len(exc.partial.frame) > 1 else None
                sim = None if sim is None else {c: sim[c].to_numpy() for c in sim.columns}
                steps = int(round(exc.time_s / self.dt)) if exc.time_s is not None else 0
                diverged.append(a)
            except JSBSimError as exc:
                raise AerosimError(f"diagnosis replay from t = {a:g} s: {exc}") from None
            self.runs += 1
            self.steps += steps
            frames.append(self._sample(sim, a, self.times[w]))
        return ReplayOutputs(frames, diverged)

    def _sample(self, sim: dict[str, np.ndarray] | None, a: float, tw: np.ndarray) -> dict[str, np.ndarray]:
        """Simulated channels at the measured times, as the vanes and the IMU see them."""
        if sim is None:
            return {"time_s": tw, **{c: np.full(tw.size, np.nan) for c in self.channels}}
        return {"time_s": tw, **self.view.sample(sim, a, tw, self.channels)}

    def _post(self, raw: ReplayOutputs, aug: Augmentation | None) -> ReplayOutputs:
        """The sensors' view: the base model's output transforms, then the candidate's."""
        fns = [f for f in (self.base_aug.outputs, aug.outputs if aug is not None else None) if f is not None]
        if not fns:
            return raw
        frames = []
        for f in raw.frames:
            f = dict(f)   # an output transform replaces a channel's array, never writes into it
            for fn in fns:
                f = fn(f)
            frames.append(f)
        return ReplayOutputs(frames, raw.diverged)

    def run(self, aug: Augmentation | None) -> ReplayOutputs:
        """The replay of the base model plus ``aug`` (None: the base model alone)."""
        if aug is None:
            return self.base
        if aug.simulates:
            raw = self._simulate(compose([self.base_aug, aug]), aug.windows)
        else:
            raw = self.base_raw
        return self._post(raw, aug)

    # ------------------------------------------------------------------ residuals
    def vector(self, out: ReplayOutputs, scale: bool = True) -> np.ndarray:
        """(simulated - measured) stacked per window and channel (/ scale); NaN where not simulated."""
        sim = np.concatenate([out.frames[w][c] for w, c, _ in self._rows])
        r = sim - self.meas_vector
        r[self._heading] = (r[self._heading] + np.pi) % (2 * np.pi) - np.pi  # headings wrap at 2 pi
        return r / self.row_scale if scale else r

    def residual(self, aug: Augmentation | None) -> np.ndarray:
        """Scaled residual vector; rows a diverged window did not reach count as 10 scales."""
        r = self.vector(self.run(aug))
        return np.where(np.isfinite(r), r, 10.0)

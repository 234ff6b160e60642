"""Open-loop replay driven by the measured surfaces, and the comparison with the flight.

The paper validates the identified model the way flight-test engineers trust (its Fig. 15): an
open-loop simulation, no control system, driven by the measured elevon and rudder deflections,
compared with the flight measurements. :func:`replay` does that in JSBSim:

* the initial state is the flight's at the start time — the measured channels (the alpha and beta
  vanes corrected for the boom's rate-induced flow angles) or, when given, the step-1
  reconstruction (:mod:`aerosim.ident.reconstruction`), which also removes the sensor biases;
* the surfaces are the measured positions, interpolated to each step, the actuators switched off;
* the simulated channels are sampled at the flight's times, the accelerations moved to the IMU.

A **windowed** replay restarts from the flight's state every ``window`` seconds, so that the
growth of the error can be read window by window — on a vehicle whose short period is unstable, one
long open-loop run only shows the divergence. A run that leaves the flight envelope stops there
and reports when, instead of failing the whole replay.

:func:`compare` gives, per channel and window, the RMS and maximum error, the bias, the correlation
and Theil's inequality coefficient TIC = rms(y_s - y_m) / (rms(y_s) + rms(y_m)).
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .errors import AerosimError, JSBSimError
from .flightdata import FlightData
from .jsbsim.build import write_aircraft
from .jsbsim.simulator import SimulationError, Simulator
from .params import ParameterSet
from .vehicle import Vehicle
from .vectors import cross

#: Display names of the channels in figures.
LABELS = {"alpha_rad": "α", "beta_rad": "β", "p_rad_s": "p", "q_rad_s": "q", "r_rad_s": "r", "phi_rad": "φ",
          "theta_rad": "θ", "mach": "Mach", "h_m": "h", "ax_m_s2": "a_x", "ay_m_s2": "a_y", "az_m_s2": "a_z"}
#: The channels compared, with their display factor and unit.
CHANNELS = {"alpha_rad": (180 / np.pi, "deg"), "beta_rad": (180 / np.pi, "deg"), "p_rad_s": (180 / np.pi, "deg/s"),
            "q_rad_s": (180 / np.pi, "deg/s"), "r_rad_s": (180 / np.pi, "deg/s"), "phi_rad": (180 / np.pi, "deg"),
            "theta_rad": (180 / np.pi, "deg"), "mach": (1.0, "-"), "h_m": (1e-3, "km"),
            "ax_m_s2": (1.0, "m/s^2"), "ay_m_s2": (1.0, "m/s^2"), "az_m_s2": (1.0, "m/s^2")}
#: Channels the replay needs from the flight data.
REQUIRED = ("time_s", "alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad",
            "psi_rad", "h_m", "mach")
#: What a replay records each step: the compared channels and what the sensors' view needs (the
#: simulator reads every recorded property every step; fewer is faster).
REPLAY_RECORD = ("time_s", "h_m", "tas_m_s", "mach", "alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s",
                 "phi_rad", "theta_rad", "psi_rad", "ax_m_s2", "ay_m_s2", "az_m_s2")
_EXTRA = {"pdot_rad_s2": ("accelerations/pdot-rad_sec2", 1.0), "qdot_rad_s2": ("accelerations/qdot-rad_sec2", 1.0),
          "rdot_rad_s2": ("accelerations/rdot-rad_sec2", 1.0)}


@dataclass(frozen=True)
class SensorView:
    """Where the vanes and the IMU sit: from the simulated CG states to what those sensors read."""

    x_boom: float                 # body x of the air-data boom [m]
    r_imu: np.ndarray | None      # body position of the IMU [m]

    @classmethod
    def of(cls, vehicle: Vehicle) -> "SensorView":
        sensors = {s.name: s for s in vehicle.sensors}
        boom, imu = sensors.get("air_data"), sensors.get("imu")
        return cls(float(vehicle.to_body(boom.position_m)[0]) if boom is not None else 0.0,
                   vehicle.to_body(imu.position_m) if imu is not None else None)

    def sample(self, sim, t0: float, tw: np.ndarray, channels) -> dict[str, np.ndarray]:
        """``channels`` of a run started at ``t0`` (its record: a DataFrame or ``{channel: array}``)
        at the absolute times ``tw``: the vanes with the rate-induced flow at the boom, the
        accelerations at the IMU; NaN after the run ended."""
        ts = np.asarray(sim["time_s"]) + t0
        inside = tw <= ts[-1] + 1e-9

        memo: dict[str, np.ndarray] = {}

        def at(c):   # (out's arrays are changed in place only after their last use here)
            if c not in memo:
                memo[c] = np.interp(tw, ts, sim[c])
            return memo[c]

        out = {c: at(c) if c in sim else np.full(tw.size, np.nan) for c in channels}
        if "tas_m_s" in sim:
            v = at("tas_m_s")
            if "alpha_rad" in out:
                out["alpha_rad"] -= at("q_rad_s") * self.x_boom / v
            if "beta_rad" in out:
                out["beta_rad"] += at("r_rad_s") * self.x_boom / v
        if self.r_imu is not None and "pdot_rad_s2" in sim:
            w = np.column_stack([at(c) for c in ("p_rad_s", "q_rad_s", "r_rad_s")])
            wd = np.column_stack([at(c) for c in ("pdot_rad_s2", "qdot_rad_s2", "rdot_rad_s2")])
            lever = cross(wd, self.r_imu) + cross(w, cross(w, self.r_imu))
            for i, c in enumerate(("ax_m_s2", "ay_m_s2", "az_m_s2")):
                if c in out:
                    out[c] += lever[:, i]
        for y in out.values():
            y[~inside] = np.nan
        return out


@dataclass
class ReplayRun:
    """One parameter set's replay: simulated channels at the flight's times over the windows."""

    label: str
    frame: pd.DataFrame
    windows: list[tuple[float, float]]
    diverged: list[dict] = field(default_factory=list)
    seconds: float = 0.0        # the JSBSim runs (initial conditions, steps, recording)
    steps: int = 0
    build_seconds: float = 0.0  # generating and validating the aircraft file


def input_channels(vehicle: Vehicle) -> list[str]:
    """The measured inputs a replay is driven by: the surface positions, and the thrust if powered."""
    return [s.channel for s in vehicle.surfaces] + (["thrust_n"] if vehicle.thrust is not None else [])


def thrust_loads(part: pd.DataFrame, vehicle: Vehicle, t0: float = 0.0) -> pd.DataFrame | None:
    """The measured thrust as the simulator's external body-axis load history, times from ``t0``
    (None: unpowered)."""
    if vehicle.thrust is None:
        return None
    loads = vehicle.thrust_loads(part["thrust_n"].to_numpy())
    return pd.DataFrame({"time_s": part["time_s"].to_numpy() - t0, **loads})


def shifted(loads: pd.DataFrame | None, t0: float) -> pd.DataFrame | None:
    """A load history (from :func:`thrust_loads`) with its times counted from ``t0``."""
    return None if loads is None else loads.assign(time_s=loads["time_s"] - t0)


def check_flight(flight: FlightData, vehicle: Vehicle, start: float, end: float) -> pd.DataFrame:
    """The part of the flight a replay uses; clear errors for missing channels and time gaps."""
    f = flight.frame
    surf = input_channels(vehicle)
    missing = [c for c in REQUIRED + tuple(surf) if c not in f.columns]
    if missing:
        raise AerosimError(f"{flight.meta.get('source', 'flight data')}: the replay needs channel(s) "
                           f"{', '.join(missing)}")
    t = f["time_s"].to_numpy()
    if start < t[0] - 1e-9 or end > t[-1] + 1e-9 or not end > start:
        raise AerosimError(f"replay window [{start:g}, {end:g}] s is not inside the flight's "
                           f"[{t[0]:g}, {t[-1]:g}] s")
    sel = (t >= start - 1e-9) & (t <= end + 1e-9)
    part = f[sel].reset_index(drop=True)
    dt = np.diff(part["time_s"].to_numpy())
    step = float(np.median(dt))
    gaps = np.flatnonzero(dt > 3.5 * step)
    if gaps.size:
        k = gaps[0]
        raise AerosimError(f"flight data: time gap of {dt[k]:.3f} s at t = {part['time_s'].iloc[k]:.3f} s "
                           f"(more than a few samples of {step:.3f} s): replay each side separately")
    bad = [c for c in REQUIRED + tuple(surf) if not np.all(np.isfinite(part[c]))]
    if bad:
        k = int(np.flatnonzero(~np.isfinite(part[bad[0]].to_numpy(float)))[0])
        row = int(np.flatnonzero(sel)[k])
        raise AerosimError(f"{flight.meta.get('source', 'flight data')}: channel(s) {', '.join(bad)} not finite "
                           f"inside the replay window (first: {bad[0]} at t = {part['time_s'].iloc[k]:.3f} s, "
                           f"data row {row + 1})")
    if (m := float(part["mach"].max())) > vehicle.max_mach:
        k = int(np.argmax(part["mach"].to_numpy()))
        raise AerosimError(f"flight data: Mach {m:.3f} at t = {part['time_s'].iloc[k]:.2f} s is beyond the model's "
                           f"range for {vehicle.name} ([model] max_mach = {vehicle.max_mach:g} in "
                           f"{vehicle.source or 'vehicle.toml'})")
    return part


def initial_state(part: pd.DataFrame, t0: float, vehicle: Vehicle, reconstruction: pd.DataFrame | None) -> dict:
    """The flight's state at ``t0`` for the simulator's initial conditions."""
    t = part["time_s"].to_numpy()

    def at(frame, times, c):
        y = frame[c].to_numpy()
        if c in ("psi_rad", "phi_rad"):   # a heading through north jumps by 2 pi between two samples
            k = int(np.clip(np.searchsorted(times, t0), 1, len(times) - 1))
            pair = np.unwrap(y[k - 1:k + 1])
            return float(np.interp(t0, times[k - 1:k + 1], pair)) if len(times) > 1 else float(y[0])
        return float(np.interp(t0, times, y))

    if reconstruction is not None:
        tr = reconstruction["time_s"].to_numpy()
        row = {c: at(reconstruction, tr, c) for c in
               ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad", "psi_rad",
                "h_m", "mach")}
    else:
        row = {c: at(part, t, c) for c in REQUIRED[1:]}
        x = SensorView.of(vehicle).x_boom
        if x != 0.0 and "tas_m_s" in part.columns:
            v = at(part, t, "tas_m_s")
            row["alpha_rad"] += row["q_rad_s"] * x / v
            row["beta_rad"] -= row["r_rad_s"] * x / v
    for c in ("lat_rad", "lon_rad"):
        if c in part.columns:
            row[c] = at(part, t, c)
    return row


def replay(flight: FlightData, vehicle: Vehicle, params: ParameterSet, start: float, end: float,
           window: float | None = None, label: str | None = None, mode: str = "tabulated",
           dt: float = 1.0 / 120.0, reconstruction: pd.DataFrame | None = None, aircraft_dir=None,
           initial_correction=None) -> ReplayRun:
    """Replay ``flight`` from ``start`` to ``end`` with ``params`` (windowed when ``window`` is set).

    ``initial_correction``: callable(window start) -> dict added to each window's initial state
    (an output-error fit's, :meth:`aerosim.corrections.Corrections.initial_correction`)."""
    part = check_flight(flight, vehicle, start, end)
    windows = replay_windows(start, end, window)
    t_build = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="aerosim-replay-") as tmp:
        built = write_aircraft(vehicle, params, mode, aircraft_dir or tmp)
        sim = Simulator(built.path, vehicle, dt=dt, check_load=False, extra_channels=_EXTRA, max_rate_rad_s=5.0,
                        record=REPLAY_RECORD, max_angle_rad=np.radians(MAX_ANGLE_DEG))
        build_seconds = time.perf_counter() - t_build
        t_start = time.perf_counter()
        frame, diverged, steps = run_windows(sim, part, vehicle, windows, reconstruction,
                                             initial_correction=initial_correction)
        seconds = time.perf_counter() - t_start
    return ReplayRun(label or params.name or "parameters", frame, windows, diverged, seconds, steps, build_seconds)


#: A replay whose angle of attack or sideslip goes beyond this has left the envelope [deg]: the
#: structured model is fitted over a database's alpha range (FTB1: -2 to 16 deg) and means nothing
#: at a departure's tens of degrees, where the body rates may still be small.
MAX_ANGLE_DEG = 40.0


def replay_windows(start: float, end: float, window: float | None) -> list[tuple[float, float]]:
    """The (start, end) of each restart window (one window when ``window`` is None)."""
    edges = [start] if not window else list(np.arange(start, end - 1e-9, window))
    return [(a, min(a + window, end) if window else end) for a in edges]


def run_windows(sim: Simulator, part: pd.DataFrame, vehicle: Vehicle, windows: list[tuple[float, float]],
                reconstruction: pd.DataFrame | None = None, channels=tuple(CHANNELS),
                times: np.ndarray | None = None, initial_correction=None) -> tuple[pd.DataFrame, list[dict], int]:
    """Run ``sim`` over each window from the flight's state, driven by the measured inputs; the
    simulated ``channels`` at the flight's times (``part``, from :func:`check_flight`, or ``times``)."""
    t_part = part["time_s"].to_numpy()
    surf = {s.channel: part[s.channel].to_numpy() for s in vehicle.surfaces}
    t_meas = t_part if times is None else np.asarray(times, float)
    view = SensorView.of(vehicle)
    thrust = thrust_loads(part, vehicle)
    out, diverged, steps = [], [], 0
    for a, b in windows:
        after = t_part >= a - 1e-9
        surfaces = {"time_s": t_part[after] - a, **{c: y[after] for c, y in surf.items()}}
        ic = initial_state(part, a, vehicle, reconstruction)
        if initial_correction is not None:
            for c, d in initial_correction(a).items():
                if c in ic:
                    ic[c] = ic[c] + d
        tw = t_meas[(t_meas >= a - 1e-9) & (t_meas <= b + 1e-9)]
        try:
            res = sim.run(ic, b - a, surfaces, surface_input="position", external=shifted(thrust, a),
                          record_times=tw - a)
            record, stop = res.channels(), res.stop_reason
            steps += res.steps
        except SimulationError as exc:
            record = exc.partial.frame if exc.partial is not None else pd.DataFrame({"time_s": [0.0]})
            left = exc.time_s - sim.dt if exc.time_s is not None else float(record["time_s"].iloc[-1])
            diverged.append({"window_start_s": a, "left_envelope_s": a + left, "message": str(exc)})
            stop = "diverged"
        except JSBSimError as exc:
            raise AerosimError(f"replay from t = {a:g} s: {exc}") from None
        if stop == "ground":
            diverged.append({"window_start_s": a, "left_envelope_s": a + float(record["time_s"][-1]),
                             "message": "ground contact"})
        if out:   # a window's samples start after the previous window's last
            tw = tw[tw > out[-1]["time_s"][-1] + 1e-9]
        out.append({"time_s": tw, "window_start_s": np.full(tw.size, float(a)), **view.sample(record, a, tw, channels)})
    frame = {c: np.concatenate([o[c] for o in out]) for c in out[0]}
    return pd.DataFrame(frame), diverged, steps


def tic(sim: np.ndarray, meas: np.ndarray) -> float:
    """Theil's inequality coefficient, 0 (perfect) to 1."""
    ok = np.isfinite(sim) & np.isfinite(meas)
    if not ok.any():
        return float("nan")
    s, m = sim[ok], meas[ok]
    den = np.sqrt(np.mean(s ** 2)) + np.sqrt(np.mean(m ** 2))
    return float(np.sqrt(np.mean((s - m) ** 2)) / den) if den > 0 else 0.0


def measured_channels(flight: FlightData) -> list[str]:
    """The compared channels the flight measured (not those a job filled in: :func:`aerosim.jobs.prepare`)."""
    assumed = set(flight.meta.get("assumed_channels", ()))
    return [c for c in CHANNELS if c in flight.frame.columns and c not in assumed]


def compare(flight: FlightData, runs: list[ReplayRun], channels=tuple(CHANNELS),
            per_window: bool = False) -> pd.DataFrame:
    """Metrics per parameter set, channel (and window): rms, max, bias, correlation, TIC, coverage."""
    f = flight.frame
    rows = []
    for run in runs:
        groups = [(None, run.frame)] if not per_window else list(run.frame.groupby("window_start_s"))
        for key, g in groups:
            t = g["time_s"].to_numpy()
            for c in channels:
                if c not in measured_channels(flight) or c not in g.columns:
                    continue
                m = np.interp(t, f["time_s"], f[c])
                s = g[c].to_numpy()
                ok = np.isfinite(s)
                e = s[ok] - m[ok]
                rows.append({"params": run.label, "channel": c, "window_start_s": key,
                             "rms": float(np.sqrt(np.mean(e ** 2))) if e.size else np.nan,
                             "max": float(np.max(np.abs(e))) if e.size else np.nan,
                             "bias": float(np.mean(e)) if e.size else np.nan,
                             "correlation": float(np.corrcoef(s[ok], m[ok])[0, 1]) if e.size > 2 and np.std(s[ok]) > 0 and np.std(m[ok]) > 0 else np.nan,
                             "tic": tic(s, m), "coverage": float(ok.mean())})
    return pd.DataFrame(rows)


def plot_replays(flight: FlightData, runs: list[ReplayRun], title: str = ""):
    """Flight against replays, one panel per channel (the paper's Fig. 15), windows marked."""
    from .report import _finish_grid, _pyplot

    plt = _pyplot()
    chans = measured_channels(flight)
    ncol = 3
    nrow = int(np.ceil(len(chans) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(13, 2.2 * nrow), sharex=True, squeeze=False)
    f = flight.frame
    t0 = min(r.frame["time_s"].iloc[0] for r in runs)
    t1 = max(r.frame["time_s"].iloc[-1] for r in runs)
    sel = (f["time_s"] >= t0) & (f["time_s"] <= t1)
    for ax, c in zip(axes.ravel(), chans):
        k, unit = CHANNELS[c]
        ax.plot(f["time_s"][sel], f[c][sel] * k, color="k", lw=1.0, label="flight")
        for run in runs:
            for _, g in run.frame.groupby("window_start_s"):
                ax.plot(g["time_s"], g[c] * k, lw=1.1, label=run.label, color=f"C{runs.index(run)}")
        for a, _ in runs[0].windows[1:]:
            ax.axvline(a, color="0.6", lw=0.6, ls=":")
        ax.set_ylabel(f"{LABELS[c]} [{unit}]", fontsize=8)
    _finish_grid(axes, len(chans), "time [s]")
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    uniq = dict(zip(labels, handles))
    axes.ravel()[0].legend(uniq.values(), uniq.keys(), fontsize=7)
    fig.suptitle(title or "Open-loop replay driven by the measured surfaces", fontsize=11)
    fig.tight_layout()
    return fig


def plot_residuals(flight: FlightData, runs: list[ReplayRun], channels=("alpha_rad", "q_rad_s", "theta_rad", "az_m_s2")):
    """Replay minus flight against time, windows marked."""
    from .report import _finish_grid, _pyplot

    plt = _pyplot()
    fig, axes = plt.subplots(len(channels), 1, figsize=(11, 1.9 * len(channels)), sharex=True, squeeze=False)
    f = flight.frame
    for ax, c in zip(axes[:, 0], channels):
        k, unit = CHANNELS[c]
        for i, run in enumerate(runs):
            g = run.frame
            m = np.interp(g["time_s"], f["time_s"], f[c])
            ax.plot(g["time_s"], (g[c] - m) * k, lw=0.9, color=f"C{i}", label=run.label)
        for a, _ in runs[0].windows[1:]:
            ax.axvline(a, color="0.6", lw=0.6, ls=":")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_ylabel(f"Δ{LABELS[c]} [{unit}]", fontsize=8)
    _finish_grid(axes, len(channels), "time [s]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Replay residuals (simulated − measured)", fontsize=11)
    fig.tight_layout()
    return fig



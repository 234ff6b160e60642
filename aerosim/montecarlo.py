"""Monte Carlo dispersion: replays of a flight with parameter sets drawn from the identified
uncertainty, and the percentile bands of every channel.

The draws: every free parameter of the set (the identified ones, whose ``std`` is their corrected
Cramér-Rao bound) independently normal around its value with its 1 sigma — the parameter files
hold no correlations. They are all drawn up front from one seeded generator, so the bands are the
same whichever executor ran the replays and in whatever order the chunks came back.

The replays: one tabulated JSBSim aircraft per worker, loaded once, with the free gains written
as dispersion gains (:func:`aerosim.jsbsim.xmlwriter.generate`: Eq. 16 is linear in F0 and Fsup,
so a draw is set as property increments, not a new file); each draw is
:func:`aerosim.replay.run_windows` over the same windows as :func:`aerosim.replay.replay`.

Execution through one interface, :func:`run_montecarlo`: a local process pool by default, a Dask
``distributed`` cluster when given a scheduler address (or a ``Client``). Results are streamed, as
each chunk arrives, into ``draws.npy`` (a memory-mapped float32 array draws x channels x times) on
disk; the bands are then computed channel by channel from it. Beside the band of the simulated
channel (parameter uncertainty alone) comes the *predictive* band of what the sensor would read —
each draw plus its seeded sensor noise (vehicle.toml) — and for both the share of the flight's
samples inside the 95 % band.
"""

from __future__ import annotations

import os
import tempfile
import time
from concurrent.futures import as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import AerosimError
from .flightdata import FlightData
from .params import ParameterSet
from .replay import _EXTRA, CHANNELS, check_flight, measured_channels, replay_windows, run_windows
from .vehicle import Vehicle
from .workers import process_pool

PERCENTILES = (2.5, 25.0, 50.0, 75.0, 97.5)
CHANNEL_LIST = tuple(CHANNELS)



def nanpercentile_columns(y: np.ndarray, q) -> np.ndarray:
    """``np.nanpercentile(y, q, axis=0)`` (linear interpolation), vectorised over the columns.

    Once any value is NaN (a draw that left the envelope), numpy computes each column's percentiles
    in a Python loop, which for a Monte Carlo's thousands of sample times cost more than the replays.
    Here: one sort (NaNs last), then numpy's own interpolation between the order statistics of each
    column's finite values, so the same numbers; NaN where a column has none."""
    y = np.asarray(y, float)
    s = np.sort(y, axis=0)
    n = np.sum(~np.isnan(y), axis=0)
    qs = np.atleast_1d(np.asarray(q, float)) / 100.0
    out = np.full((qs.size,) + y.shape[1:], np.nan)
    ok = n > 0
    cols, m = np.flatnonzero(ok), n[ok]
    for i, f in enumerate(qs):
        v = (m - 1) * f
        lo = np.floor(v).astype(int)
        hi = np.minimum(lo + 1, m - 1)
        t = v - lo
        a, b = s[lo, cols], s[hi, cols]
        d = b - a
        out[i, cols] = np.where(t >= 0.5, b - d * (1 - t), a + d * t)
    return out

def draw_parameters(params: ParameterSet, n: int, seed: int = 0) -> tuple[list[str], np.ndarray]:
    """The free parameters' names and an (n, k) array of draws: independent normals, value +- std."""
    has_std = params.std[params.free] > 0
    names = [nm for nm, ok in zip(params.free_names, has_std) if ok]
    if not names:
        raise AerosimError(f"{params.source or 'parameter set'}: no free parameter with a 1 sigma > 0 to draw")
    for nm in names:
        if nm.rsplit(".", 1)[1] not in ("F0", "Fsup"):
            raise AerosimError(f"{params.source or 'parameter set'}: free parameter {nm} is a shape parameter; "
                               "the dispersion draws the gains' F0 and Fsup only")
    rng = np.random.default_rng(seed)
    mean = params.values[params.free][has_std]
    std = params.std[params.free][has_std]
    return names, mean + std * rng.standard_normal((n, len(names)))


@dataclass
class Spec:
    """What a worker needs to replay draws: everything plain data, so it travels to Dask workers."""

    xml: str                     # the dispersion aircraft file
    name: str                    # its model name
    vehicle: Vehicle
    part: pd.DataFrame           # the flight over the replay segment
    windows: list[tuple[float, float]]
    reconstruction: pd.DataFrame | None
    names: list[str]             # the drawn parameters
    mean: np.ndarray             # their values in the aircraft file
    dt: float
    initial: dict = field(default_factory=dict)   # window start -> initial-state correction

    def initial_correction(self, a: float) -> dict:
        return self.initial.get(a, {})


class _Worker:
    """One loaded aircraft; replays draws by setting the dispersion properties."""

    def __init__(self, spec: Spec):
        from .jsbsim.simulator import Simulator
        from .jsbsim.xmlwriter import dispersion_prop

        self.spec = spec
        self._tmp = tempfile.TemporaryDirectory(prefix="aerosim-mc-")
        path = Path(self._tmp.name) / f"{spec.name}.xml"
        path.write_text(spec.xml, encoding="utf-8")
        self.sim = Simulator(path, spec.vehicle, dt=spec.dt, check_load=False, extra_channels=_EXTRA,
                             max_rate_rad_s=5.0)
        self.props = [dispersion_prop(*nm.rsplit(".", 1)) for nm in spec.names]
        self.times = spec.part["time_s"].to_numpy()
        self.times = self.times[(self.times >= spec.windows[0][0] - 1e-9) & (self.times <= spec.windows[-1][1] + 1e-9)]

    def run(self, draws: np.ndarray) -> np.ndarray:
        out = np.full((draws.shape[0], len(CHANNEL_LIST), self.times.size), np.nan, np.float32)
        for i, theta in enumerate(draws):
            for prop, d in zip(self.props, theta - self.spec.mean):
                self.sim.fdm[prop] = float(d)
            frame, _, _ = run_windows(self.sim, self.spec.part, self.spec.vehicle, self.spec.windows,
                                      self.spec.reconstruction, initial_correction=self.spec.initial_correction)
            t = frame["time_s"].to_numpy()
            for j, c in enumerate(CHANNEL_LIST):
                out[i, j] = np.interp(self.times, t, frame[c].to_numpy(), left=np.nan, right=np.nan)
        return out


_WORKERS: dict[int, _Worker] = {}   # per process: spec id -> loaded worker


def _pool_init(spec: Spec) -> None:
    _WORKERS.clear()
    _WORKERS[0] = _Worker(spec)


def _pool_chunk(args) -> tuple[int, np.ndarray]:
    start, draws = args
    return start, _WORKERS[0].run(draws)


def _dask_chunk(start: int, draws: np.ndarray, spec: Spec) -> tuple[int, np.ndarray]:
    key = id(spec)
    worker = _WORKERS.get(key)
    if worker is None:
        _WORKERS.clear()
        worker = _WORKERS[key] = _Worker(spec)
    return start, worker.run(draws)


@dataclass
class MonteCarloResult:
    """Bands and coverage of a dispersion run (the draws themselves stay on disk)."""

    n: int
    names: list[str]
    times: np.ndarray
    bands: dict[str, np.ndarray]       # channel -> (len(PERCENTILES), T)
    measured: dict[str, np.ndarray]    # channel -> (T,) flight
    coverage_95: dict[str, float]      # share of flight samples inside the 2.5-97.5 % band
    predictive: dict[str, np.ndarray]  # channel -> (2, T): the 95 % band with the sensor noise added
    coverage_95_predictive: dict[str, float]
    diverged_draws: int
    seconds: float
    executor: str
    workers: int
    draws_path: Path | None = None
    extra: dict = field(default_factory=dict)

    def summary(self) -> dict:
        return {"n": self.n, "parameters": self.names, "executor": self.executor, "workers": self.workers,
                "seconds": round(self.seconds, 3), "replays_per_s": round(self.n / self.seconds, 2),
                "diverged_draws": self.diverged_draws,
                "coverage_95": {c: round(v, 4) for c, v in self.coverage_95.items()},
                "mean_coverage_95": round(float(np.mean(list(self.coverage_95.values()))), 4),
                "coverage_95_predictive": {c: round(v, 4) for c, v in self.coverage_95_predictive.items()}}

    def bands_frame(self) -> pd.DataFrame:
        cols = {"time_s": self.times}
        for c, b in self.bands.items():
            for k, p in enumerate(PERCENTILES):
                cols[f"{c}_p{p:g}"] = b[k]
            if c in self.predictive:
                cols[f"{c}_p2.5_predictive"], cols[f"{c}_p97.5_predictive"] = self.predictive[c]
            if c in self.measured:
                cols[f"{c}_flight"] = self.measured[c]
        return pd.DataFrame(cols)


def run_montecarlo(flight: FlightData, vehicle: Vehicle, params: ParameterSet, n: int, out_dir,
                   start: float, end: float, window: float | None = None,
                   reconstruction: pd.DataFrame | None = None, seed: int = 0, scheduler=None,
                   workers: int | None = None, chunk: int = 20, dt: float = 1.0 / 120.0,
                   progress: bool = False, initial_correction=None) -> MonteCarloResult:
    """Replay ``flight`` with ``n`` parameter sets drawn from ``params``' uncertainty (module docstring).

    scheduler : None (local process pool of ``workers``, default all cores), a Dask scheduler
        address (``"tcp://host:8786"``) or a ``distributed.Client``
    out_dir : gets ``draws.npy`` (n x channels x times, float32), streamed as chunks arrive
    """
    from .jsbsim.build import write_aircraft
    from .jsbsim.xmlwriter import model_name

    if n < 1:
        raise AerosimError(f"-n must be at least 1, got {n}")
    t0 = time.perf_counter()
    part = check_flight(flight, vehicle, start, end)
    names, draws = draw_parameters(params, n, seed)
    gains = tuple(dict.fromkeys(nm.rsplit(".", 1)[0] for nm in names))
    with tempfile.TemporaryDirectory(prefix="aerosim-mc-build-") as tmp:
        built = write_aircraft(vehicle, params, "tabulated", tmp, dispersion=gains)
        xml = built.path.read_text(encoding="utf-8")
    windows = replay_windows(start, end, window)
    initial = {a: dict(initial_correction(a)) for a, _ in windows} if initial_correction is not None else {}
    spec = Spec(xml, model_name(vehicle, "tabulated"), vehicle, part, windows, reconstruction, names,
                np.array([params.value(nm) for nm in names]), dt, initial)
    times = part["time_s"].to_numpy()
    times = times[(times >= windows[0][0] - 1e-9) & (times <= windows[-1][1] + 1e-9)]
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    final = out / "draws.npy"
    tmp_path = out / ".draws.npy.tmp"
    store = np.lib.format.open_memmap(tmp_path, mode="w+", dtype=np.float32,
                                      shape=(n, len(CHANNEL_LIST), times.size))
    chunks = [(i, draws[i:i + chunk]) for i in range(0, n, chunk)]
    bar = _bar(n, progress)
    try:
        if scheduler is None:
            workers = int(workers or os.cpu_count() or 1)
            executor = "process pool"
            with process_pool(workers, _pool_init, (spec,)) as pool:
                futures = [pool.submit(_pool_chunk, c) for c in chunks]
                for fut in as_completed(futures):
                    i, arr = fut.result()
                    store[i:i + arr.shape[0]] = arr
                    bar.update(arr.shape[0])
        else:
            executor, workers = _run_dask(scheduler, chunks, spec, store, bar)
        store.flush()
        del store
        os.replace(tmp_path, final)
    except BaseException:
        Path(tmp_path).unlink(missing_ok=True)
        raise
    finally:
        bar.close()
    data = np.load(final, mmap_mode="r")
    f = flight.frame
    noise = sensor_noise(vehicle)
    bands, measured, coverage, predictive, coverage_pred = {}, {}, {}, {}, {}
    diverged = np.zeros(n, bool)
    for j, c in enumerate(CHANNEL_LIST):
        y = np.asarray(data[:, j, :], float)
        diverged |= ~np.isfinite(y).all(axis=1)
        if not np.isfinite(y).any():
            bands[c] = np.full((len(PERCENTILES), times.size), np.nan)
            continue
        bands[c] = nanpercentile_columns(y, PERCENTILES)
        if c in noise:  # what the sensor would read: each draw plus its seeded noise
            rng = np.random.default_rng([seed, j])
            predictive[c] = nanpercentile_columns(y + noise[c] * rng.standard_normal(y.shape), (2.5, 97.5))
        if c in measured_channels(flight):
            m = np.interp(times, f["time_s"], f[c])
            measured[c] = m
            coverage[c] = _inside(m, bands[c][0], bands[c][-1])
            if c in predictive:
                coverage_pred[c] = _inside(m, *predictive[c])
    del data
    return MonteCarloResult(n, names, times, bands, measured, coverage, predictive, coverage_pred,
                            int(diverged.sum()), time.perf_counter() - t0, executor, workers, final)


def _inside(m: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    ok = np.isfinite(lo) & np.isfinite(hi)
    return float(np.mean((m[ok] >= lo[ok]) & (m[ok] <= hi[ok]))) if ok.any() else float("nan")


def sensor_noise(vehicle: Vehicle) -> dict[str, float]:
    """1 sigma of each channel's sensor noise (the first sensor that lists it)."""
    out: dict[str, float] = {}
    for sensor in vehicle.sensors:
        for c, v in sensor.noise.items():
            out.setdefault(c, float(v))
    return out


def _run_dask(scheduler, chunks, spec: Spec, store, bar) -> tuple[str, int]:
    from .workers import dask_client

    with dask_client(scheduler) as client:
        from distributed import as_completed as dask_completed

        spec_future = client.scatter(spec, broadcast=True)
        futures = [client.submit(_dask_chunk, i, d, spec_future, pure=False) for i, d in chunks]
        for fut in dask_completed(futures):
            i, arr = fut.result()
            store[i:i + arr.shape[0]] = arr
            bar.update(arr.shape[0])
            fut.release()
        workers = len(client.scheduler_info().get("workers", {}))
    return "dask", workers


def _bar(n: int, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=n, unit="replay", disable=not enabled, mininterval=0.5)


def plot_bands(result: MonteCarloResult, channels=("alpha_rad", "q_rad_s", "theta_rad", "az_m_s2", "beta_rad",
                                                  "p_rad_s"), title: str = ""):
    """The flight inside the dispersion's 50 % and 95 % bands, one panel per channel."""
    from .replay import LABELS
    from .report import _pyplot

    plt = _pyplot()
    chans = [c for c in channels if c in result.measured]
    ncol = 2
    nrow = int(np.ceil(len(chans) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(12, 2.4 * nrow + 0.6), sharex=True, squeeze=False)
    t = result.times
    for ax, c in zip(axes.ravel(), chans):
        k, unit = CHANNELS[c]
        b = result.bands[c] * k
        if c in result.predictive:
            lo, hi = result.predictive[c] * k
            ax.fill_between(t, lo, hi, color="C1", alpha=0.15, lw=0, label="95 %, with sensor noise")
        ax.fill_between(t, b[0], b[4], color="C0", alpha=0.2, lw=0, label="95 % band")
        ax.fill_between(t, b[1], b[3], color="C0", alpha=0.35, lw=0, label="50 % band")
        ax.plot(t, b[2], color="C0", lw=0.9, label="median")
        ax.plot(t, result.measured[c] * k, color="k", lw=0.7, label="flight")
        ax.set_ylabel(f"{LABELS.get(c, c)} [{unit}]", fontsize=8)
        pred = result.coverage_95_predictive.get(c)
        ax.set_title(f"{LABELS.get(c, c)}: flight inside the 95 % band {100 * result.coverage_95[c]:.0f} %"
                     + (f", with sensor noise {100 * pred:.0f} %" if pred is not None else ""), fontsize=8)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in axes.ravel()[len(chans):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    axes.ravel()[0].legend(fontsize=7, ncol=5)
    fig.suptitle(title or f"Monte Carlo dispersion: {result.n} replays with parameters drawn from their 1σ",
                 fontsize=11)
    fig.tight_layout()
    return fig

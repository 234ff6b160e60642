"""The DTFT1 study: the paper's whole chain in one run, stage by stage, through a cache.

Stages (each keyed on its inputs, :mod:`.cache`):

1. ``database`` — the preflight aerodynamic database: ``<aircraft>/adb`` when it exists, else the
   synthetic stand-in (:mod:`aerosim.world.adb_standin`); coarsened for a reduced study;
2. ``preflight`` — the fit of the prior to it (Eq. 32, :mod:`aerosim.ident.preflight`);
3. ``dtft1``, ``dtft2`` — synthetic flights (:mod:`.data`); the world's truth goes only to the
   report's "truth" column;
4. ``identify`` — DTFT1's two-step update from the preflight set: step-1 UKF reconstruction,
   Cramér-Rao selection, step 2 (Eq. 33-34);
5. ``replay_dtft1`` — open-loop replays of DTFT1 with the preflight and the identified sets (Fig. 15);
6. ``predict_dtft2`` — DTFT2 replayed with the same two sets: the structured model beyond the
   trajectory it was identified on;
7. ``effect_flight``, ``diagnose`` — a DTFT1 flight carrying an effect withheld from the model, and
   the gap diagnosis of it with the identified set (:mod:`aerosim.gap`).

The world is reached only through :mod:`.data`, to make data (database stand-in, flights) and the
truth column; identification, replay and diagnosis see the measured channels, the vehicle and
parameter sets.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import pandas as pd

from ..adb import AeroDatabase
from ..errors import AerosimError
from ..flightdata import FlightData
from ..params import ParameterSet
from ..vehicle import Vehicle
from . import data
from .cache import StageCache, StageRecord, digest


@dataclass
class StudyConfig:
    """What the study runs. ``reduced()`` is the quick version the default test run uses."""

    aircraft: Path
    dtft1_seed: int = 1
    dtft2_seed: int = 2
    effect: str = "unsteady"            # the effect withheld from the model, for the diagnosis
    effect_seed: int = 3
    background: tuple[str, ...] = ("turbulence=1",)
    dtft1_duration_s: float | None = None   # None: the mission's
    dtft2_duration_s: float | None = None
    replay_segment_s: tuple[float, float] = (17.0, 44.0)
    replay_window_s: float = 5.0
    predict_segment_s: tuple[float, float] = (15.0, 130.0)
    predict_window_s: float = 5.0
    diagnose_segment_s: tuple[float, float] = (17.0, 45.0)
    candidates: tuple[str, ...] | None = None    # None: the whole library
    database_every: int = 1             # keep every n-th Mach and alpha of each sweep's grid
    preflight_starts: int = 3

    @classmethod
    def reduced(cls, aircraft: Path) -> "StudyConfig":
        """Short DTFT2, coarse database grids, one start, two candidates: a minute or two."""
        return cls(aircraft, dtft2_duration_s=40.0, predict_segment_s=(15.0, 38.0), database_every=3,
                   preflight_starts=1, candidates=("unsteady_alphadot", "air_data_delay"),
                   diagnose_segment_s=(17.0, 35.0))

    def as_dict(self) -> dict:
        d = asdict(self)
        d["aircraft"] = str(self.aircraft)
        return d


@dataclass
class StudyResult:
    """Everything the report draws on (each stage's product) and how the stages ran."""

    config: StudyConfig
    vehicle: Vehicle
    prior: ParameterSet
    database: AeroDatabase
    preflight: ParameterSet
    preflight_report: object
    dtft1: FlightData           # measured
    dtft2: FlightData
    truth: ParameterSet         # the synthetic world's truth: the report's Table 1 column only
    identification: object      # aerosim.ident.postflight.PostflightResult
    replay_dtft1: list          # [ReplayRun preflight, ReplayRun identified]
    predict_dtft2: list
    effect_flight: FlightData
    diagnosis: object           # aerosim.gap.Diagnosis
    limits: object = None       # aerosim.ident.limits.LimitReport of the preflight fit
    stages: list[StageRecord] = field(default_factory=list)
    seconds: float = 0.0


def coarsen(db: AeroDatabase, every: int) -> AeroDatabase:
    """The database on every ``every``-th Mach and alpha of each sweep's grid (the ends kept)."""
    if every <= 1:
        return db
    meta = {**db.meta, "sweeps": {}}
    keep = pd.Series(False, index=db.frame.index)
    for name, grid in db.meta.get("sweeps", {}).items():
        g = dict(grid)
        for col in ("mach", "alpha_rad"):
            vals = list(g.get(col, []))
            if len(vals) > 2:
                g[col] = sorted(set(vals[::every]) | {vals[-1]})
        meta["sweeps"][name] = g
        rows = db.frame["sweep"] == name
        for col in ("mach", "alpha_rad"):
            if col in g:
                rows &= db.frame[col].round(8).isin([round(v, 8) for v in g[col]])
        keep |= rows
    out = AeroDatabase(db.frame[keep].reset_index(drop=True), meta, db.source)
    out.validate(f"{db.source} (every {every})")
    return out


def run_study(config: StudyConfig, cache_dir: Path | None, progress: Callable[[str], None] | None = None) -> StudyResult:
    """Run (or load from the cache) every stage of the study."""
    from ..gap import diagnose
    from ..ident.postflight import identify_flight
    from ..ident.preflight import fit_preflight
    from ..replay import replay

    t_all = time.perf_counter()
    try:
        data.check_effects((config.effect,) + tuple(config.background))
    except AerosimError as exc:
        raise AerosimError(f"--effect {config.effect}: {exc}") from None
    cache = StageCache(cache_dir, progress)
    aircraft = Path(config.aircraft)
    vehicle = Vehicle.load(aircraft)
    prior_path = aircraft / "params" / "prior.json"
    if not prior_path.is_file():
        raise AerosimError(f"{prior_path}: the study fits the prior to the database; no prior.json in the aircraft")
    prior = ParameterSet.load(prior_path)
    vehicle_key = digest(aircraft / "vehicle.toml")
    adb_dir = aircraft / "adb"

    def database():
        return coarsen(data.database(vehicle, adb_dir), config.database_every)

    db, k_db = cache.run("database", {"adb": digest(adb_dir) if adb_dir.is_dir() else "stand-in",
                                      "vehicle": vehicle_key, "every": config.database_every}, database,
                         "loading" if adb_dir.is_dir() else "building the stand-in")

    def preflight():
        params, report = fit_preflight(db, prior, starts=config.preflight_starts)
        params.name = f"{vehicle.name} preflight"
        return params, report

    (pre, pre_report), k_pre = cache.run("preflight", {"database": k_db, "prior": digest(prior_path),
                                                       "starts": config.preflight_starts}, preflight,
                                         f"fitting {int(prior.free.sum())} parameters to {len(db)} rows")

    from ..ident.limits import model_limits

    limits, _ = cache.run("preflight_limits", {"preflight": k_pre}, lambda: model_limits(db, pre),
                          "where the model cannot follow the database")

    world_key = {"aircraft": vehicle_key, "world_params": digest(aircraft / "params")}

    def flight(stage, scenario, seed, effects, duration):
        return cache.run(stage, {**world_key, "scenario": scenario, "seed": seed, "effects": list(effects),
                                 "duration": duration},
                         lambda: data.fly(scenario, effects, seed, aircraft, duration),
                         f"flying {scenario.upper()} (seed {seed})")

    fl1, k1 = flight("dtft1", "dtft1", config.dtft1_seed, config.background, config.dtft1_duration_s)
    fl2, k2 = flight("dtft2", "dtft2", config.dtft2_seed, config.background, config.dtft2_duration_s)
    dtft1, dtft2 = fl1.measured, fl2.measured

    def identify():
        res = identify_flight(dtft1, vehicle, pre)
        res.params.name = f"{vehicle.name} identified on DTFT1"
        return res

    ident, k_id = cache.run("identify", {"flight": k1, "preflight": k_pre, "vehicle": vehicle_key}, identify,
                            "step-1 UKF, Cramér-Rao selection, step 2")

    def replays(flight_, segment, window, recon):
        return [replay(flight_, vehicle, p, segment[0], segment[1], window=window, label=label,
                       reconstruction=recon) for p, label in ((pre, "preflight"), (ident.params, "identified"))]

    rep1, _ = cache.run("replay_dtft1", {"flight": k1, "identify": k_id, "segment": config.replay_segment_s,
                                         "window": config.replay_window_s},
                        lambda: replays(dtft1, config.replay_segment_s, config.replay_window_s,
                                        ident.reconstruction.frame), "open-loop replays")
    seg2 = _clip_segment(config.predict_segment_s, dtft2)
    rep2, _ = cache.run("predict_dtft2", {"flight": k2, "identify": k_id, "segment": seg2,
                                          "window": config.predict_window_s},
                        lambda: replays(dtft2, seg2, config.predict_window_s, None), "replays of DTFT2")

    fl_eff, k_eff = flight("effect_flight", "dtft1", config.effect_seed,
                           (config.effect,) + tuple(config.background), config.dtft1_duration_s)
    eff = fl_eff.measured
    diag, _ = cache.run("diagnose", {"flight": k_eff, "identify": k_id, "segment": config.diagnose_segment_s,
                                     "candidates": config.candidates},
                        lambda: diagnose(eff, vehicle, ident.params, start=config.diagnose_segment_s[0],
                                         end=config.diagnose_segment_s[1],
                                         candidates=list(config.candidates) if config.candidates else None),
                        "gap diagnosis of DTFT1 with a withheld effect")
    return StudyResult(config, vehicle, prior, db, pre, pre_report, dtft1, dtft2, fl1.truth, ident, rep1, rep2, eff, diag,
                       limits, cache.records, time.perf_counter() - t_all)


def _clip_segment(segment: tuple[float, float], flight) -> tuple[float, float]:
    t = flight.time_s
    return float(max(segment[0], t[0])), float(min(segment[1], t[-1] - 0.5))

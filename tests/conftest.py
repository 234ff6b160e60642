"""Shared fixtures: the shipped FTB1 vehicle and parameter set, and a fully populated random set."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aerosim import ParameterSet, StructuredAeroModel
from aerosim.mach import PARAM_NAMES

ROOT = Path(__file__).resolve().parents[1]
FTB1 = ROOT / "aircraft" / "ftb1"


def random_parameter_set(seed: int = 0) -> ParameterSet:
    """Every gain non-zero, with valid but non-trivial shapes (exercises every term)."""
    rng = np.random.default_rng(seed)
    p = ParameterSet.zeros(name=f"random {seed}")
    g = p.values.shape[0]
    col = {n: i for i, n in enumerate(PARAM_NAMES)}
    p.values[:, col["F0"]] = rng.normal(0.0, 1.0, g)
    p.values[:, col["Fsup"]] = rng.normal(0.0, 1.0, g)
    p.values[:, col["m"]] = rng.uniform(0.2, 1.5, g)
    p.values[:, col["eps"]] = rng.uniform(0.1, 2.0, g)
    p.values[:, col["h1"]] = rng.uniform(0.0, 0.5, g)
    p.values[:, col["h2"]] = rng.uniform(0.0, 0.3, g)
    p.values[:, col["xi"]] = rng.uniform(1.0, 4.0, g)
    p.values[:, col["g1"]] = rng.uniform(-0.3, 0.5, g)
    p.values[:, col["y1"]] = rng.uniform(0.5, 3.0, g)
    p.values[:, col["g2"]] = rng.uniform(0.0, 1.0, g)
    p.values[:, col["y2"]] = rng.uniform(0.5, 3.0, g)
    p.values[:, col["h"]] = rng.uniform(3.0, 15.0, g)
    p.free[:] = True
    p.validate()
    return p


@pytest.fixture(scope="session")
def prior() -> ParameterSet:
    """The engineering prior (Table 1 preflight values, assumed shapes): the preflight fit's start."""
    return ParameterSet.load(FTB1 / "params" / "prior.json")


@pytest.fixture(scope="session")
def preflight() -> ParameterSet:
    """The shipped preflight set: the prior fitted to the database (aerosim identify preflight)."""
    return ParameterSet.load(FTB1 / "params" / "preflight.json")


@pytest.fixture(scope="session")
def preflight_model(preflight) -> StructuredAeroModel:
    return StructuredAeroModel(preflight)


@pytest.fixture(scope="session")
def random_params() -> ParameterSet:
    return random_parameter_set(0)


@pytest.fixture(scope="session")
def random_model(random_params) -> StructuredAeroModel:
    return StructuredAeroModel(random_params)


@pytest.fixture(scope="session")
def vehicle():
    """The shipped FTB1 vehicle description."""
    from aerosim.vehicle import Vehicle

    return Vehicle.load(FTB1)


@pytest.fixture(scope="session")
def seeded_dtft1():
    """One seeded synthetic DTFT1 flight (no withheld effect), shared by the slower tests."""
    from aerosim.world import fly

    return fly("dtft1", seed=11)


def database_from_model(params: ParameterSet, meta_like):
    """A database made by the model of ``params`` itself, on the grid of ``meta_like``'s sweeps
    (the preflight fit's self-check: a fit from another start must recover ``params``)."""
    import pandas as pd

    from aerosim.adb import STATE_COLUMNS, AeroDatabase, grid_rows
    from aerosim.catalog import COEFFICIENTS

    frames = []
    for name, grid in meta_like.meta["sweeps"].items():
        rows = pd.DataFrame(grid_rows(grid), columns=list(STATE_COLUMNS))
        rows.insert(0, "sweep", name)
        frames.append(rows)
    f = pd.concat(frames, ignore_index=True)
    c = StructuredAeroModel(params).coefficients(AeroDatabase(f, meta_like.meta, "model-made").states()).as_array()
    for i, name in enumerate(COEFFICIENTS):
        f[name] = c[:, i]
        f[f"sigma_{name}"] = 0.01
    return AeroDatabase(f, meta_like.meta, "model-made")


def jsbsim_forms_match(aircraft_dir, mode: str, tmp_path, gains) -> None:
    """The JSBSim file of ``mode`` for the aircraft's preflight set agrees with numpy through the probe,
    and the probe sees each of ``gains`` (set to zero, the comparison fails)."""
    from aerosim.jsbsim.build import write_aircraft
    from aerosim.jsbsim.validate import compare, probe, sample_states, validate_aircraft
    from aerosim.vehicle import Vehicle

    v = Vehicle.load(aircraft_dir)
    p = ParameterSet.load(aircraft_dir / "params" / "preflight.json")
    built = write_aircraft(v, None if mode == "callback" else p, mode, tmp_path, validate=False)
    saved = p.save(tmp_path / "p.json")
    report = validate_aircraft(built.path, v, p, built.generated, n_states=24, params_path=saved)
    assert report.passed, report.failures
    states = sample_states(24, surfaces=tuple(s.name for s in v.surfaces))
    rows = probe(built.path, states, "callback" if mode == "callback" else "xml", saved)
    for gain in gains:
        assert not compare(rows, v, p.copy().set(gain, 0.0), mode, built.generated, states).passed, gain

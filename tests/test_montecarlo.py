"""Monte Carlo dispersion: the run-time dispersion gains, the draws, and the executors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerosim.cli import main
from aerosim.errors import AerosimError
from aerosim.jsbsim.build import write_aircraft
from aerosim.jsbsim.simulator import Simulator
from aerosim.jsbsim.xmlwriter import dispersion_prop
from aerosim.montecarlo import PERCENTILES, draw_parameters, run_montecarlo

DRAWN = ("CL.F_uw.F0", "Cm.F_uw.F0", "Cm.F_e1.Fsup")


@pytest.fixture(scope="module")
def few_free(preflight):
    """The preflight set with three gains' parameters free (their database 1 sigma)."""
    p = preflight.copy()
    p.free[:] = False
    for n in DRAWN:
        p.set(n, free=True)
    return p


@pytest.fixture(scope="module")
def dtft1():
    from aerosim.world import fly

    return fly("dtft1", seed=1, duration_s=30.0).measured


def test_dispersion_properties_equal_a_rebuilt_aircraft(tmp_path, vehicle, preflight):
    shift = {"CL.F_uw.Fsup": -0.3, "Cm.F_uw.F0": 0.05, "Cm.G_uq.F0": 0.7}
    gains = tuple(n.rsplit(".", 1)[0] for n in shift)
    disp = write_aircraft(vehicle, preflight, "tabulated", tmp_path / "disp", dispersion=gains)
    shifted = preflight.copy()
    for n, d in shift.items():
        shifted.set(n, shifted.value(n) + d)
    plain = write_aircraft(vehicle, shifted, "tabulated", tmp_path / "plain")
    a = Simulator(disp.path, vehicle, dt=1 / 120, check_load=False)
    b = Simulator(plain.path, vehicle, dt=1 / 120, check_load=False)
    for n, d in shift.items():
        a.fdm[dispersion_prop(*n.rsplit(".", 1))] = d
    for mach in (0.7, 1.02, 1.3):
        ic = {"h_m": 15000.0, "mach": mach, "alpha_rad": 0.09, "theta_rad": -0.2, "q_rad_s": 0.05}
        a.set_initial_conditions(ic)
        b.set_initial_conditions(ic)
        for _ in range(3):
            a.fdm.run()
            b.fdm.run()
        for c in ("CL", "Cm"):
            # both within the tables' tolerance (1e-4 of each gain's largest value) of Eq. 16
            assert a.fdm[f"aerosim/coeff/{c}"] == pytest.approx(b.fdm[f"aerosim/coeff/{c}"], rel=3e-4, abs=1e-5)
    # and the increments do change the coefficients
    cm = a.fdm["aerosim/coeff/Cm"]
    for n in shift:
        a.fdm[dispersion_prop(*n.rsplit(".", 1))] = 0.0
    a.fdm.run()
    assert abs(a.fdm["aerosim/coeff/Cm"] - cm) > 1e-3


def test_draws_are_seeded_and_refuse_shape_parameters(few_free, preflight):
    n1, d1 = draw_parameters(few_free, 50, seed=3)
    n2, d2 = draw_parameters(few_free, 50, seed=3)
    assert n1 == n2 == sorted(DRAWN, key=few_free.free_names.index)
    np.testing.assert_array_equal(d1, d2)
    assert not np.array_equal(d1, draw_parameters(few_free, 50, seed=4)[1])
    p = few_free.copy()
    p.set("Cm.F_uw.m", free=True, std=0.1)
    with pytest.raises(AerosimError, match="shape parameter"):
        draw_parameters(p, 5)
    none = preflight.copy()
    none.free[:] = False
    with pytest.raises(AerosimError, match="no free parameter"):
        draw_parameters(none, 5)


def test_dask_local_cluster_gives_the_pool_bands(tmp_path, vehicle, few_free, dtft1):
    distributed = pytest.importorskip("distributed")
    kw = dict(start=17.0, end=23.0, window=3.0, seed=7, chunk=3)
    pool = run_montecarlo(dtft1, vehicle, few_free, 8, tmp_path / "pool", workers=2, **kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        dask = run_montecarlo(dtft1, vehicle, few_free, 8, tmp_path / "dask", scheduler=client, **kw)
    assert pool.executor == "process pool" and dask.executor == "dask"
    for c in pool.bands:
        np.testing.assert_array_equal(pool.bands[c], dask.bands[c])
    for c in pool.predictive:
        np.testing.assert_array_equal(pool.predictive[c], dask.predictive[c])
    np.testing.assert_array_equal(np.load(tmp_path / "pool" / "draws.npy"), np.load(tmp_path / "dask" / "draws.npy"))
    spread = pool.bands["q_rad_s"][-1] - pool.bands["q_rad_s"][0]
    assert np.nanmax(spread) > 0          # the draws do move the replay
    assert pool.bands["q_rad_s"].shape == (len(PERCENTILES), pool.times.size)


def test_montecarlo_cli_writes_bands(tmp_path, few_free, dtft1):
    dtft1.to_csv(tmp_path / "flight.csv")
    few_free.save(tmp_path / "p.json")
    out = tmp_path / "mc"
    assert main(["montecarlo", str(tmp_path / "flight.csv"), "--params", str(tmp_path / "p.json"), "-n", "6",
                 "--start", "17", "--end", "21", "--workers", "1", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["n"] == 6 and set(s["coverage_95"]) >= {"alpha_rad", "q_rad_s"}
    assert 0.0 <= s["mean_coverage_95"] <= 1.0
    # the sensor noise widens the band of what the sensor reads
    assert all(s["coverage_95_predictive"][c] >= s["coverage_95"][c] for c in ("alpha_rad", "q_rad_s"))
    for name in ("bands.png", "bands.csv", "draws.npy"):
        assert (out / name).stat().st_size > 0
    assert not list(out.glob(".*tmp*"))
    assert main(["montecarlo", str(tmp_path / "flight.csv"), "--params", str(tmp_path / "p.json"), "-n", "0",
                 "--out", str(tmp_path / "bad")]) == 2


def test_the_column_percentiles_are_numpys_nanpercentile_bit_for_bit():
    """The bands' percentiles (vectorised over the sample times) against np.nanpercentile on draws
    with NaNs (diverged draws) and an all-NaN column: the same numbers, bit for bit."""
    import warnings

    from aerosim.montecarlo import PERCENTILES, nanpercentile_columns

    rng = np.random.default_rng(1)
    for rows in (1, 2, 57, 300):
        y = rng.normal(size=(rows, 400))
        y[rng.random(y.shape) < 0.15] = np.nan
        y[:, 0] = np.nan
        for q in (PERCENTILES, (2.5, 97.5)):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)   # numpy on the all-NaN column
                ref = np.nanpercentile(y, q, axis=0)
            assert np.array_equal(nanpercentile_columns(y, q), ref, equal_nan=True), (rows, q)

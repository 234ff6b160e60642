"""Benchmarks for the closing notes (``pytest -m benchmark -s``); they measure, they do not assert speed."""

from __future__ import annotations

import time

import numpy as np
import pytest

from aerosim import AeroState
from aerosim.aero import STATE_FIELDS


def _best(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


@pytest.mark.benchmark
def test_model_throughput(preflight_model, random_model):
    rng = np.random.default_rng(0)
    n = 100_000
    s = AeroState(**{f: rng.uniform(0.0, 0.2, n) for f in STATE_FIELDS})
    s.mach[:] = rng.uniform(0.3, 1.5, n)
    batch = _best(lambda: preflight_model.coefficients(s), 5)
    batch_full = _best(lambda: random_model.coefficients(s), 5)
    args = s.row(0)
    k = 5000
    one = _best(lambda: [preflight_model.coefficients_one(**args) for _ in range(k)], 3) / k
    jac = _best(lambda: preflight_model.jacobian(AeroState(**{f: getattr(s, f)[:10_000] for f in STATE_FIELDS})), 3)
    print(f"\nmodel batch: {n / batch:,.0f} states/s (target >= 200,000)"
          f"\nmodel batch, every gain non-zero: {n / batch_full:,.0f} states/s"
          f"\nmodel single state: {one * 1e6:.1f} us/state (target <= 50 us)"
          f"\njacobian, {len(preflight_model.params.free_names)} free parameters: {10_000 / jac:,.0f} states/s")
    assert np.isfinite(batch) and np.isfinite(one)

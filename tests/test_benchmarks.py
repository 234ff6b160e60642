"""Benchmarks for the closing notes (``pytest -m benchmark -s -n 0``); they measure, they do not assert
speed. The measurements are :mod:`aerosim.bench`'s (``aerosim bench`` runs them all in one go)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerosim import bench


@pytest.mark.benchmark
def test_model_throughput(preflight):
    r = bench.model_evaluation(preflight)
    print(f"\nmodel batch: {r['batch_states_per_s']:,.0f} states/s (target >= 200,000)"
          f"\nmodel single state: {r['single_state_us']:.1f} us/state (target <= 50 us)")
    assert r["batch_states_per_s"] > 0 and r["single_state_us"] > 0


@pytest.mark.benchmark
def test_jsbsim_steps_per_second(vehicle, preflight):
    """Bare JSBSim step loops side by side, rounds interleaved; ratios to x24b (issue 3 targets)."""
    r = bench.jsbsim_steps(vehicle, preflight)
    print("\n" + json.dumps({k: round(v, 3) for k, v in r["ratio_to_x24b"].items()}))
    assert all(np.isfinite(v) and v > 0 for v in r["steps_per_s"].values())


@pytest.mark.benchmark
def test_world_flight_and_database_time():
    """One 60-s DTFT1 flight (100 Hz, FCS, sensors; target < 2 s) and the database (target < 30 s)."""
    from aerosim.vehicle import Vehicle
    from aerosim.world import fly
    from aerosim.world.adb_standin import build_database

    from conftest import FTB1

    fly("dtft1")  # warm-up: imports, trim table
    flight = bench._best(lambda: fly("dtft1", seed=1), 3)
    flight2 = bench._best(lambda: fly("dtft2", seed=1), 1)
    vehicle = Vehicle.load(FTB1)
    adb = bench._best(lambda: build_database(vehicle), 3)
    print(f"\nDTFT1 flight, 60 s at 100 Hz with FCS and sensors: {flight:.2f} s (target < 2 s)"
          f"\nDTFT2 flight, 140 s: {flight2:.2f} s"
          f"\npreflight database stand-in ({len(build_database(vehicle))} rows): {adb:.3f} s (target < 30 s)")
    assert flight > 0 and adb > 0


@pytest.mark.benchmark
def test_replay_and_reconstruction_time(vehicle, preflight, seeded_dtft1):
    """27-s replay at 120 Hz (target <= 0.1 s) beside a bare JSBSim loop of the same steps; the
    step-1 UKF beside a plain filterpy loop of the same filter."""
    from aerosim.ident.postflight import identify_flight

    params = identify_flight(seeded_dtft1.measured, vehicle, preflight).params
    rep = bench.replay_speed(seeded_dtft1.measured, vehicle, params)
    ukf = bench.ukf_speed(seeded_dtft1.measured, vehicle)
    print(f"\nreplay: {rep['replay_s']:.3f} s for {rep['steps']} steps (bare JSBSim x{rep['replay_over_bare']:.2f}, "
          f"the diagnosis's run x{rep['diagnosis_run_over_bare']:.2f})"
          f"\nstep-1 UKF: {ukf['us_per_step']:.0f} us/step, plain filterpy {ukf['plain_filterpy_us_per_step']:.0f} "
          f"us/step (x{ukf['speedup_over_plain_filterpy']:.1f})")
    assert rep["replay_s"] > 0 and ukf["us_per_step"] > 0


def test_bench_table_renders_every_measurement():
    """The report of ``aerosim bench`` from a result of the shape run_bench returns."""
    r = {"cpu_count": 2, "quick": True, "wall_seconds": 1.0,
         "jsbsim": {"steps_per_s": {"FTB1 tabulated": 2.0, "x24b": 4.0}, "ratio_to_x24b": {"FTB1 tabulated": 0.5,
                                                                                          "x24b": 1.0},
                    "targets_ratio_to_x24b": {"FTB1 tabulated": 0.8},
                    "mach_flown": {"FTB1 tabulated": (0.74, 0.81), "x24b": (0.8, 0.9)}, "seconds_flown": 10.0},
         "model": {"batch_states_per_s": 1e6, "single_state_us": 10.0},
         "replay": {"replay_s": 0.05, "replay_run_s": 0.05, "bare_jsbsim_s": 0.02, "replay_over_bare": 2.5,
                    "diagnosis_run_s": 0.03, "diagnosis_run_over_bare": 1.5, "build_s": 1.9},
         "ukf": {"us_per_step": 500.0, "plain_filterpy_us_per_step": 15000.0, "speedup_over_plain_filterpy": 30.0,
                 "step1_seconds": 1.5, "step1_linearised_seconds": 3.25},
         "preflight_fit": {"rows": 10, "starts": 1, "seconds": 0.5, "converged": True, "max_error_pct": 1.0,
                           "plain_seconds": 1.0, "plain_converged": False, "map_over_plain": 0.5, "target_s": 120},
         "diagnosis": {"seconds": 50.0, "answer": "none", "speedup_2_over_1": 1.6, "same_answers": True,
                       "profile": [{"stage": "which, round 1: 15 candidates", "seconds": 30.0, "replays": 3000,
                                    "steps": 1500000}]},
         "montecarlo": {"n": 10, "workers_1": {"seconds": 2.0}, "workers_2": {"seconds": 1.1, "peak_worker_rss_mb": 200},
                        "speedup_2_over_1": 1.8, "seconds_per_1000_on_2": 110.0, "parent_peak_rss_mb": 300},
         "coverage": {"seeds": 3, "c172_3211_output_error": {"estimates": 27, "corrected": 0.8519,
                                                             "conventional": 0.7037, "seconds": 120.0},
                      "ftb1_dtft1_two_step": {"estimates": 36, "corrected": 0.9167, "conventional": 0.5, "seconds": 60.0}},
         "record_diagnosis": {"seconds": 23.4, "record_s": 60.0, "rate_hz": 50.0, "answer": "none", "target_s": 120},
         "gap_benchmark": {"suite_seconds": 236.0, "scenarios": 14, "top1_accuracy": 1.0, "target_s": 240,
                           "four_local_s": 65.2, "four_dask_s": 70.4, "dask_over_local": 1.08,
                           "dask_same_answers": True}}
    md = bench.table(r)
    for text in ("3 seeds each", "| output error, c172 elevator 3-2-1-1 (longitudinal) | 27 | 85.2 % | 70.4 % | 120 |",
                 "| two-step, FTB1 DTFT1 | 36 | 91.7 % | 50.0 % | 60 |", "FTB1 tabulated", "0.50", "≥ 0.8", "0.74-0.81", "10 s timed", "×1.80", "110.0 s", "answer none", "×30.0 faster", "3.25 s",
                 "1.60x over 1 worker", "which, round 1: 15 candidates | 30.0 | 3000 | 1,500,000", "(×2.50) | ≤ 1.5× |", "the bare loop (×1.50) | ≤ 1.5× |", "(building the aircraft 1.9 s)",
                 "60-s, 50-Hz record (c172), whole library, 2 workers | 23.4 s (answer none) | | ≤ 120 s |",
                 "14 scenarios, local pool | 236 s (top-1 100 %)", "70.4 s | local pool 65.2 s (×1.08; same answers: True)"):
        assert text in md, text


@pytest.mark.slow
def test_bench_quick_end_to_end(tmp_path):
    from aerosim.cli import main

    assert main(["bench", "--quick", "--coverage-seeds", "1", "--out", str(tmp_path)]) == 0
    s = json.loads((tmp_path / "summary.json").read_text())
    assert {"jsbsim", "model", "replay", "ukf", "preflight_fit", "diagnosis", "record_diagnosis", "gap_benchmark",
            "montecarlo", "coverage"} <= set(s)
    assert 0.0 <= s["coverage"]["ftb1_dtft1_two_step"]["corrected"] <= 1.0
    assert (tmp_path / "bench.md").stat().st_size > 0

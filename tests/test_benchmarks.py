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


def _jsbsim_baseline(name: str, dt: float):
    """One of JSBSim's own shipped aircraft (a speed baseline only), at a flying condition."""
    import jsbsim

    from aerosim.jsbsim.loader import INTEGRATOR_PROPS, captured_output

    with captured_output():
        fdm = jsbsim.FGFDMExec(None)
        fdm.set_debug_level(0)
        fdm.set_dt(dt)
        assert fdm.load_model(name)
        fdm.disable_output()  # the ball's <output> would write BallOut.csv into the working directory
    for prop in INTEGRATOR_PROPS:
        fdm[prop] = 5
    for prop, v in (("ic/h-sl-ft", 50000.0), ("ic/mach", 0.8), ("ic/alpha-rad", 0.08), ("ic/theta-rad", -0.2)):
        fdm[prop] = v
    fdm.run_ic()
    return fdm


@pytest.mark.benchmark
def test_jsbsim_steps_per_second(tmp_path, preflight):
    """Bare JSBSim step loops side by side, rounds interleaved; ratios to x24b (issue 3 targets)."""
    from aerosim.jsbsim.build import write_aircraft
    from aerosim.jsbsim.callback import CallbackCoupling
    from aerosim.jsbsim.simulator import Simulator
    from aerosim.vehicle import Vehicle

    from conftest import FTB1

    dt, n, rounds = 0.005, 2000, 7
    vehicle = Vehicle.load(FTB1)
    model = __import__("aerosim").StructuredAeroModel(preflight)
    ic = {"h_m": 15000.0, "mach": 0.8, "alpha_rad": 0.087, "theta_rad": -0.26}
    loops = {}
    for mode in ("analytic", "tabulated", "callback"):
        built = write_aircraft(vehicle, preflight, mode, tmp_path / mode)
        sim = Simulator(built.path, vehicle, model=model, dt=dt, check_load=False)
        sim.set_initial_conditions(ic)
        loops[f"FTB1 {mode}"] = sim._callback.step if mode == "callback" else sim.fdm.run
        if mode == "callback":
            assert isinstance(sim._callback, CallbackCoupling)
    for name in ("x24b", "ball"):
        loops[name] = _jsbsim_baseline(name, dt).run

    def run(step):
        for _ in range(n):
            step()

    best = {k: np.inf for k in loops}
    for _ in range(rounds):
        for k, step in loops.items():
            t = time.perf_counter()
            run(step)
            best[k] = min(best[k], time.perf_counter() - t)
    rate = {k: n / v for k, v in best.items()}
    targets = {"FTB1 tabulated": 0.8, "FTB1 analytic": 0.5, "FTB1 callback": 0.1}
    lines = ["", "| aircraft | steps/s | x24b = 1 | target |", "|---|---:|---:|---:|"]
    for k, r in rate.items():
        tgt = f">= {targets[k]}" if k in targets else ""
        lines.append(f"| {k} | {r:,.0f} | {r / rate['x24b']:.2f} | {tgt} |")
    print("\n".join(lines))
    assert all(np.isfinite(r) and r > 0 for r in rate.values())


@pytest.mark.benchmark
def test_world_flight_and_database_time():
    """One 60-s DTFT1 flight (100 Hz, FCS, sensors; target < 2 s) and the database (target < 30 s)."""
    from aerosim.vehicle import Vehicle
    from aerosim.world import fly
    from aerosim.world.adb_standin import build_database

    from conftest import FTB1

    fly("dtft1")  # warm-up: imports, trim table
    flight = _best(lambda: fly("dtft1", seed=1), 3)
    flight2 = _best(lambda: fly("dtft2", seed=1), 1)
    vehicle = Vehicle.load(FTB1)
    adb = _best(lambda: build_database(vehicle), 3)
    print(f"\nDTFT1 flight, 60 s at 100 Hz with FCS and sensors: {flight:.2f} s (target < 2 s)"
          f"\nDTFT2 flight, 140 s: {flight2:.2f} s"
          f"\npreflight database stand-in ({len(build_database(vehicle))} rows): {adb:.3f} s (target < 30 s)")
    assert flight > 0 and adb > 0


@pytest.mark.benchmark
def test_replay_and_reconstruction_time(tmp_path, preflight):
    """27-s replay at 120 Hz (target <= 0.1 s, tabulated) beside a bare JSBSim loop of the same steps;
    step-1 UKF over the 27-s window at 100 Hz (target < 10 s) beside a plain filterpy UKF loop."""
    from filterpy.kalman import MerweScaledSigmaPoints, UnscentedKalmanFilter

    from aerosim.ident.reconstruction import N_STATE, FlightPathReconstruction
    from aerosim.jsbsim.build import write_aircraft
    from aerosim.jsbsim.simulator import Simulator
    from aerosim.replay import replay
    from aerosim.vehicle import Vehicle
    from aerosim.world import fly

    from conftest import FTB1

    from aerosim.world import truth_parameters

    vehicle = Vehicle.load(FTB1)
    flight = fly("dtft1", seed=1).measured
    truth = truth_parameters(preflight)  # a replay that does not diverge: all 27 s are run
    runs = [replay(flight, vehicle, truth, 17.0, 44.0, mode="tabulated") for _ in range(3)]
    rep = min(r.seconds for r in runs)
    built = write_aircraft(vehicle, preflight, "tabulated", tmp_path)
    sim = Simulator(built.path, vehicle, dt=1 / 120, check_load=False)
    sim.set_initial_conditions({"h_m": 18000, "mach": 0.6, "alpha_rad": 0.12, "theta_rad": -1.3})
    t = time.perf_counter()
    for _ in range(runs[0].steps):
        sim.fdm.run()
    bare = time.perf_counter() - t

    fpr = FlightPathReconstruction(vehicle)
    rec = min((fpr.run(flight, 17.0, 44.0) for _ in range(2)), key=lambda r: r.seconds)
    # the same filter through filterpy's own per-sigma-point loop, 200 steps, scaled to the window
    f = flight.frame[(flight.frame["time_s"] >= 17.0) & (flight.frame["time_s"] <= 44.0)]
    pts = MerweScaledSigmaPoints(N_STATE, alpha=1e-3, beta=2.0, kappa=0.0)
    ukf = UnscentedKalmanFilter(N_STATE, 9, 0.01, hx=lambda x: fpr.h_imu(x[None])[0],
                                fx=lambda x, dt: fpr.fx(x[None], dt)[0], points=pts)
    ukf.x, ukf.P = fpr._initial(f)
    ukf.Q = fpr._Q(0.01)
    ukf.R = np.diag(fpr._noise()["imu"] ** 2)
    Z = f[["p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad", "psi_rad"]].to_numpy()
    n = 200
    t = time.perf_counter()
    for k in range(n):
        ukf.predict()
        ukf.update(Z[k])
    plain = (time.perf_counter() - t) * len(f) / n
    print(f"\nreplay 27 s at 120 Hz ({runs[0].steps} steps, tabulated): {rep:.3f} s (target <= 0.1 s); "
          f"bare JSBSim run of the same steps {bare:.3f} s (replay/bare = {rep / bare:.1f})"
          f"\nstep-1 UKF + RTS over 27 s at 100 Hz: {rec.seconds:.2f} s (forward {rec.forward_seconds:.2f} s; "
          f"target < 10 s); plain filterpy UKF loop, IMU updates only, extrapolated: {plain:.1f} s "
          f"(ratio {plain / rec.forward_seconds:.1f})")
    assert rep > 0 and plain > 0

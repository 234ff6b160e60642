"""Identification: preflight fit (Eq. 32), step-1 reconstruction, Cramér-Rao selection, update."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pandas as pd
import pytest

from aerosim.adb import AeroDatabase
from aerosim.aero import StructuredAeroModel
from aerosim.catalog import COEFFICIENTS
from aerosim.ident.postflight import coloured_covariance, identify_flight
from aerosim.ident.preflight import fit_errors, fit_preflight
from aerosim.ident.reconstruction import FlightPathReconstruction
from aerosim.ukf import CovarianceRepairWarning, repair_covariance
from aerosim.world import world_truth

from conftest import FTB1, database_from_model


@pytest.fixture(scope="module")
def flight(seeded_dtft1):
    return seeded_dtft1


@pytest.fixture(scope="module")
def identified(flight, vehicle, preflight):
    return identify_flight(flight.measured, vehicle, preflight)


def test_preflight_fit_recovers_known_parameters_from_a_model_made_database(preflight):
    stand_in = AeroDatabase.load(FTB1 / "adb")
    known = preflight.copy()
    rng = np.random.default_rng(5)
    k = known.free
    known.values[k] = known.values[k] * rng.uniform(0.8, 1.25, int(k.sum()))
    db = database_from_model(known, stand_in)
    fitted, report = fit_preflight(db, preflight, shapes=False)
    from aerosim.catalog import CATALOG
    from aerosim.ident.preflight import STAGES

    in_data = {b for _, _, bases in STAGES for b in bases}
    k = k & np.array([t.basis in in_data for t in CATALOG])[:, None]  # alpha-dot terms: no data, prior kept
    assert np.allclose(fitted.values[k], known.values[k], rtol=1e-6, atol=1e-9)
    assert max(report.max_error_pct.values()) < 1e-5


def test_shipped_preflight_meets_the_fit_error_target(preflight):
    report = fit_errors(AeroDatabase.load(FTB1 / "adb"), preflight)
    assert max(report.max_error_pct.values()) <= 2.0, report.max_error_pct


@pytest.mark.slow
def test_shipped_preflight_is_the_fit_of_the_shipped_database(preflight):
    import importlib.util

    spec = importlib.util.spec_from_file_location("bp", FTB1.parents[1] / "scripts" / "build_ftb1_preflight.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    params, report = mod.build()
    # Bit for bit only on the CPU type that wrote the file: the stages end at their evaluation
    # budget, so the last bits of the BLAS kernels move the poorly determined shape parameters
    # (seen: C_S predictions 0.7 % of its range apart, with the same fit errors). What must not
    # move is how well the fit matches the database, and what it predicts beyond that error.
    db = AeroDatabase.load(FTB1 / "adb")
    span = np.ptp(db.coefficients(), axis=0)
    new, shipped = (StructuredAeroModel(p).coefficients(db.states()).as_array() for p in (params, preflight))
    assert np.all(np.max(np.abs(new - shipped), axis=0) <= 0.01 * span), np.max(np.abs(new - shipped), axis=0) / span
    errors = fit_errors(db, preflight)
    for c in COEFFICIENTS:
        assert abs(report.max_error_pct[c] - errors.max_error_pct[c]) <= 0.05, c
        assert abs(report.rms_error_pct[c] - errors.rms_error_pct[c]) <= 0.02, c
    assert params.free_names == preflight.free_names  # the same gains carried into step 2
    assert report.seconds < 300


def test_the_map_preflight_fit_reproduces_itself_on_another_thread_count_and_start():
    """The issue's reproducibility test, on the FTB1 database at every second breakpoint: the MAP
    fit on one BLAS thread, and on two from a prior whose every value is moved in its 9th digit (a
    stand-in for another CPU's last bits), land on the same set within the stated tolerance
    (aerosim.ident.preflight.REPRODUCIBLE_*), every stage converged. The plain fit, so perturbed,
    moved predictions by 0.68 % of C_S's range and its free parameters by up to 22 sigma (measured)."""
    from aerosim.ident.preflight import REPRODUCIBLE_PARAMETER_SIGMA, REPRODUCIBLE_PREDICTION_PCT
    from aerosim.params import ParameterSet
    from aerosim.study.pipeline import coarsen

    db = coarsen(AeroDatabase.load(FTB1 / "adb"), 2)
    prior = ParameterSet.load(FTB1 / "params" / "prior.json")
    moved = prior.copy()
    moved.values = prior.values * (1.0 + 1e-9 * np.random.default_rng(5).standard_normal(prior.values.shape))
    a, ra = fit_preflight(db, prior, regularise=True, blas_threads=1)
    b, rb = fit_preflight(db, moved, regularise=True, blas_threads=2)
    assert all(s.converged for s in ra.stages + rb.stages), [(s.name, s.nfev) for s in ra.stages + rb.stages]
    span = np.ptp(db.coefficients(), axis=0)
    pa, pb = (StructuredAeroModel(p).coefficients(db.states()).as_array() for p in (a, b))
    assert np.all(100 * np.max(np.abs(pa - pb), axis=0) / span <= REPRODUCIBLE_PREDICTION_PCT)
    free = a.free
    assert a.free_names == b.free_names
    assert np.max(np.abs(a.values[free] - b.values[free]) / a.std[free]) <= REPRODUCIBLE_PARAMETER_SIGMA
    assert max(ra.max_error_pct.values()) <= 3.0    # and it still fits: within the paper's bounds


def test_reconstruction_tracks_the_truth(flight, vehicle):
    rec = FlightPathReconstruction(vehicle).run(flight.measured, 17.0, 44.0)
    f, c = rec.frame, flight.clean
    for ch, tol in (("alpha_rad", 1e-3), ("q_rad_s", 5e-3), ("CL", 0.02), ("CD", 0.01), ("Cm", 0.006)):
        truth = np.interp(f["time_s"], c["time_s"], c[ch])
        assert np.sqrt(np.mean((f[ch] - truth) ** 2)) < tol, ch
    assert rec.repairs == 0
    bias = f["b_q"].iloc[-1]
    assert abs(bias - flight.truth["sensor_biases"]["gyro_rad_s"][1]) < 1e-4


@pytest.mark.parametrize("effect, limit_deg", [("wind_jet", 0.25), ("wind", 0.1), (None, 0.1)])
def test_the_sheared_wind_reconstruction_follows_a_jet_without_taking_it_for_a_vane_bias(vehicle, effect, limit_deg):
    """The diagnosis's step 1 (wind gradients as states): on a flight through the world's jet
    layer (25 m/s at 17 km, its shear changing sign at the core, crossed in about 8 s), the
    sideslip against the world's clean one. With the gradients' walk at 1e-5 (m/s)/m per sqrt(s)
    the gradient could not follow, and the cross wind went into the beta vane's bias: beta off by
    1.79 deg rms (measured 2026-12-22, seed 29); at 3e-4, 0.10 deg; the linear shear and no wind
    0.03 and 0.02 deg."""
    from aerosim.gap.bench import BACKGROUND, SEGMENT
    from aerosim.gap.diagnose import _reconstruct
    from aerosim.world import fly

    flight = fly("dtft1", ((effect,) if effect else ()) + BACKGROUND, seed=29, duration_s=SEGMENT[1] + 1.0)
    rec = _reconstruct(flight.measured, vehicle, *SEGMENT)
    sel = (rec["time_s"] > SEGMENT[0]) & (rec["time_s"] < SEGMENT[1])
    truth = np.interp(rec["time_s"], flight.clean["time_s"], flight.clean["beta_rad"])
    err = np.degrees(rec["beta_rad"] - truth)[sel]
    assert np.sqrt(np.mean(err ** 2)) < limit_deg


def test_lateral_parameters_are_reported_unidentifiable_on_dtft1(identified):
    selected = [n for w in identified.windows.values() for n in w.selected]
    lateral = [n for n in selected if n.split(".")[0] in ("CS", "Cl", "Cn")]
    assert lateral == []
    rejected = {n: r for w in identified.windows.values() for n, r in w.rejected.items()}
    for n in ("Cl.F_uv.F0", "Cn.F_uv.F0", "Cl.F_a1.F0", "Cn.F_r1.Fsup"):
        assert n in rejected and ("not excited" in rejected[n] or "bound" in rejected[n])
    for n, why in rejected.items():
        if "not excited" in why or n.split(".")[0] in ("CS", "Cl", "Cn"):
            assert identified.params.value(n) == identified.prior.value(n)  # not estimated anyway


def test_selection_resembles_table1(identified):
    """Most of the paper's Table 1 parameters are selected from one synthetic DTFT1 flight."""
    from aerosim.world.truth import table1_ratios

    selected = {n for w in identified.windows.values() for n in w.selected}
    table1 = set(table1_ratios())
    assert len(selected & table1) >= 8
    assert all(n.split(".")[0] in ("CD", "CL", "Cm") for n in selected)


def test_identified_parameters_move_towards_the_truth(identified, preflight):
    truth = world_truth(FTB1)
    tab = identified.table(truth)
    before = np.abs(tab["preflight"] - tab["truth"])
    after = np.abs(tab["estimate"] - tab["truth"])
    changed = before > 0.05 * np.abs(tab["truth"])
    assert changed.sum() >= 5
    assert np.all(after[changed] < 0.5 * before[changed])


def test_selected_parameters_lie_within_three_sigma_of_the_truth(identified, preflight):
    tab = identified.table(world_truth(FTB1))
    z = (tab["estimate"] - tab["truth"]) / tab["std_corrected"]
    assert len(tab) >= 8
    assert np.all(np.abs(z) < 3.0), dict(zip(tab["parameter"], z.round(2)))


def test_carried_parameters_stay_within_a_few_prior_sigma_of_the_truth(identified, preflight):
    """Excited but not identifiable parameters keep their joint-fit values with their prior added
    (MAP): the combinations the data cannot tell apart stay at the prior instead of wandering off
    (Cm's delta_e and delta_e x alpha gains went 166 prior sigma out without it). The truth's
    Table 1 gains sit up to 10 prior sigma from the preflight set (C_D's uw gains); taken together
    the carried values move towards the truth, and none ends beyond 5 prior sigma of it (seen:
    C_L's delta_e gain, 2.4 sigma above the truth in the prior and 4.0 below it after the fit,
    traded against C_L's alpha gains at a near-constant trim)."""
    truth = world_truth(FTB1)
    p = identified.params
    carried = (p.values != preflight.values) & ~p.free
    assert carried.sum() >= 5
    z = (p.values[carried] - truth.values[carried]) / preflight.std[carried]
    z_prior = (preflight.values[carried] - truth.values[carried]) / preflight.std[carried]
    assert np.all(np.abs(z) < 5.0), z.round(1)
    assert np.median(np.abs(z)) <= np.median(np.abs(z_prior)), (z.round(1), z_prior.round(1))


def test_smoother_transfer_reproduces_the_smoother_on_its_own_model(flight, vehicle):
    """Measurements made by step 1's own process and sensor models from a known coefficient
    history: the smoothed coefficients equal the transfer S applied to that history (the lag of a
    fast change included), not the history itself."""
    from aerosim.aero import body_to_wind_matrix
    from aerosim.flightdata import FlightData
    from aerosim.ident.postflight import SmootherTransfer

    c = flight.clean
    m = flight.measured.frame
    m = m[(m["time_s"] >= 36.0) & (m["time_s"] <= 44.0)].reset_index(drop=True)   # the safety-mode transient
    t = m["time_s"].to_numpy()
    fpr = FlightPathReconstruction(vehicle)
    fpr.lat = float(m["lat_rad"].mean())
    at = lambda col: np.interp(t, c["time_s"], c[col])  # noqa: E731
    wind = np.column_stack([at(k) for k in COEFFICIENTS])
    body = wind.copy()
    body[:, :3] = np.einsum("kji,kj->ki", body_to_wind_matrix(at("alpha_rad"), at("beta_rad")), wind[:, :3])
    x = np.zeros(fpr.n)
    V, a, b = at("tas_m_s")[0], at("alpha_rad")[0], at("beta_rad")[0]
    x[0:3] = V * np.cos(a) * np.cos(b), V * np.sin(b), V * np.sin(a) * np.cos(b)
    x[3:10] = [at(k)[0] for k in ("p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad", "psi_rad", "h_m")]
    rows = []
    for k in range(t.size):
        x[10:16] = body[k]
        X = x[None, :]
        rows.append(np.concatenate([fpr.h_imu(X)[0], fpr.h_air(X)[0], fpr.h_gps(X)[0]]))
        if k + 1 < t.size:
            x = fpr.fx(X, t[k + 1] - t[k])[0]
    cols = ["p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad", "psi_rad",
            "alpha_rad", "beta_rad", "tas_m_s", "h_m", "h_gps_m", "vn_m_s", "ve_m_s", "vd_m_s"]
    own = pd.DataFrame(np.array(rows), columns=cols)
    own.insert(0, "time_s", t)
    own["lat_rad"] = m["lat_rad"].to_numpy()
    rec = fpr.run(FlightData(own, {"source": "step 1's own model"}), linearise=True)
    y = rec.frame[list(COEFFICIENTS)].to_numpy()
    Sy = SmootherTransfer(rec)(wind[:, :, None])[:, :, 0]
    for i, name in enumerate(COEFFICIENTS):
        if name in ("CL", "Cm"):   # the ones the transient moves
            lag = np.sqrt(np.mean((y[:, i] - wind[:, i]) ** 2))
            left = np.sqrt(np.mean((y[:, i] - Sy[:, i]) ** 2))
            # S takes out 90 % of the smoother's lag (C_L: 95 %), or leaves less than 0.1 % of the
            # coefficient's change in the window (C_m, which the smoother nearly follows: a lag of
            # 1.1e-5 of a 0.0066 change, of which S leaves 3e-6; in the earlier world 1.7e-6 of 1.7e-5)
            assert left < 0.1 * lag or (name == "Cm" and left < 1e-3 * np.ptp(wind[:, i])), (name, lag, left)


@pytest.mark.slow
def test_two_sigma_coverage_over_twenty_seeds():
    """Measured in the world whose truth is off the preflight everywhere: 92.4 % of 238 selected
    estimates within 2 corrected sigma (conventional 70.6 %); in the model's image 97.0 % of 236
    (78.4 %)."""
    from aerosim.bench import two_step_coverage

    c = two_step_coverage(20)
    assert 0.80 <= c["corrected"] <= 0.99, c
    assert c["conventional"] < c["corrected"]


def test_coloured_residuals_inflate_the_bound():
    rng = np.random.default_rng(0)
    n = 4000
    J = np.column_stack([np.ones(n), np.linspace(-1, 1, n)])
    white = rng.normal(0, 1, n)
    coloured = np.convolve(rng.normal(0, 1, n + 49), np.ones(50) / np.sqrt(50), mode="valid")
    conv_w, corr_w = coloured_covariance(J, white)
    conv_c, corr_c = coloured_covariance(J, coloured)
    assert corr_w[0, 0] == pytest.approx(conv_w[0, 0], rel=0.3)
    assert corr_c[0, 0] > 10 * conv_c[0, 0]


def test_covariance_repair_warns_instead_of_crashing():
    P = np.array([[1.0, 2.0], [2.0, 1.0]])  # indefinite
    with pytest.warns(CovarianceRepairWarning):
        Q = repair_covariance(P)
    np.linalg.cholesky(Q)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        repair_covariance(np.eye(3))


def test_identify_cli_commands(tmp_path, flight):
    from aerosim.cli import main

    flight.write(tmp_path / "flight")
    out = tmp_path / "id"
    assert main(["identify", "flight", str(tmp_path / "flight"), "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["selected"] == len(s["table"]) > 0
    assert (out / "table.md").read_text().startswith("| parameter")
    assert "truth" not in (out / "table.csv").read_text()
    bad = tmp_path / "bad.csv"
    pd.DataFrame({"time_s": [0, 1], "q_rad_s": [0, 0]}).to_csv(bad, index=False)
    assert main(["identify", "flight", str(bad), "--out", str(tmp_path / "x")]) == 2


def test_corrected_least_squares_removes_the_surface_noise_bias(preflight):
    """Errors in variables: noisy elevator readings on a near-trim flight bias plain least squares."""
    import dataclasses

    from aerosim.aero import AeroState
    from aerosim.ident.postflight import _fit_coefficient

    n = 3000
    mach = np.linspace(0.6, 1.0, n)
    alpha = np.radians(7.0 + 0.2 * np.sin(np.linspace(0, 9, n)))
    de_true = np.radians(-0.7 - 0.6 * (mach - 0.6) + 0.15 * np.sin(np.linspace(0, 23, n)))
    truth = StructuredAeroModel(preflight)
    state = AeroState.from_mapping({"mach": mach, "alpha": alpha, "de": de_true})
    y = truth.coefficients(state).Cm
    names = ["Cm.F_uu.F0", "Cm.F_uw.F0", "Cm.F_e1.F0"]
    start = preflight.copy()
    for name in names:
        start.set(name, preflight.value(name) * 1.3)
    model = StructuredAeroModel(start)
    sigma = np.radians(0.05)
    plain, corrected = [], []
    for seed in range(12):
        noisy = dataclasses.replace(state, de=de_true + np.random.default_rng(seed).normal(0, sigma, n))
        plain.append(_fit_coefficient(model, noisy, y, names)[0])
        corrected.append(_fit_coefficient(model, noisy, y, names, control_var={"de": sigma ** 2})[0])
    true = np.array([preflight.value(nm) for nm in names])
    bias_plain = np.abs(np.mean(plain, axis=0) - true)
    bias_corr = np.abs(np.mean(corrected, axis=0) - true)
    assert bias_plain[2] > 0.05 * abs(true[2])       # the elevator gain is attenuated
    assert np.all(bias_corr < bias_plain / 3)


def test_the_identification_records_the_envelope_it_flew(identified, flight, vehicle):
    """Against the measured Mach and angle of attack over the identification windows (the vane's
    reading, boom flow included: within 0.5 deg of the reconstructed alpha's range)."""
    from aerosim.ident.postflight import default_windows

    env = identified.params.envelope
    assert set(env) == {"mach", "alpha_deg", "beta_deg", "q_hat", "de_deg"}
    f = flight.measured.frame
    sel = np.zeros(len(f), bool)
    for a, b, _ in default_windows(flight.measured, vehicle).values():
        sel |= (f["time_s"] >= a) & (f["time_s"] <= b)
    mach = np.quantile(f["mach"][sel], [0.005, 0.995])
    alpha = np.degrees(np.quantile(f["alpha_rad"][sel], [0.005, 0.995]))
    assert env["mach"] == pytest.approx(tuple(mach), abs=0.01)
    assert env["alpha_deg"] == pytest.approx(tuple(alpha), abs=0.5)

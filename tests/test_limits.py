"""Where the model cannot follow a database (aerosim.ident.limits): basis limit, Mach-law limit,
achieved error, on databases whose departures from the model are written here in closed form."""

from __future__ import annotations

import numpy as np
import pytest

from aerosim.adb import AeroDatabase
from aerosim.catalog import COEFFICIENTS
from aerosim.ident.limits import basis_limit_prediction, model_limits, plot_residual_map

from conftest import FTB1, database_from_model


@pytest.fixture(scope="module")
def shipped_db():
    return AeroDatabase.load(FTB1 / "adb")


@pytest.fixture(scope="module")
def model_db(preflight, shipped_db):
    return database_from_model(preflight, shipped_db)


def _with(db: AeroDatabase, coefficient: str, extra: np.ndarray) -> AeroDatabase:
    f = db.frame.copy()
    f[coefficient] = f[coefficient] + extra
    return AeroDatabase(f, db.meta, "modified")


def test_a_database_the_model_made_is_within_every_limit(preflight, model_db):
    rep = model_limits(model_db, preflight, max_nfev=5)
    for c in COEFFICIENTS:
        assert rep.basis_max_pct[c] < 1e-6 and rep.mach_law_max_pct[c] < 1e-6 and rep.achieved_max_pct[c] < 1e-6, c
    assert set(rep.verdicts().values()) == {f"within the {b:g} % bound" for b in (3, 4)}


def test_a_term_outside_the_basis_shows_as_the_basis_limit(preflight, model_db):
    """C_l plus a v w^3 term (sideslip derivative cubic in alpha; no term of Eq. 26's basis has it):
    the per-Mach free fit cannot absorb it and the report says to add terms; with the term added
    to the catalog ([model.terms] Cl = ["vwww"]) the basis limit is gone."""
    f = model_db.frame
    a, b = f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy()
    v, w = np.sin(b), np.sin(a) * np.cos(b)                 # direction cosines of the wind (Eq. 20)
    span = np.ptp(f["Cl"])
    extra = 0.3 * span * v * w ** 3 / np.max(np.abs(v * w ** 3))
    db = _with(model_db, "Cl", extra)
    rep = model_limits(db, preflight, max_nfev=5)
    assert rep.basis_max_pct["Cl"] > 3.0
    assert "add terms" in rep.verdicts()["Cl"]
    for c in ("CD", "CL", "Cm", "CS", "Cn"):       # the others untouched
        assert rep.basis_max_pct[c] < 1e-6, c
    worst = rep.worst["Cl"][0]
    assert worst["sweep"] == "beta" and abs(worst["beta_deg"]) > 5.0
    extended = preflight.extended(terms={"Cl": ("vwww",)})
    pred = basis_limit_prediction(db, extended)
    assert np.max(np.abs(pred[:, COEFFICIENTS.index("Cl")] - db.frame["Cl"])) < 1e-8 * span


def test_the_basis_limit_is_a_per_mach_least_squares_fit(preflight, model_db):
    """Against numpy's lstsq written here on one Mach number's rows, one coefficient (C_m) whose
    database has a wiggle in alpha no basis function of the model has."""
    f = model_db.frame
    a = f["alpha_rad"].to_numpy()
    db = _with(model_db, "Cm", 0.02 * np.sin(40 * a))
    pred = basis_limit_prediction(db, preflight)
    from aerosim import StructuredAeroModel

    B = StructuredAeroModel(preflight).basis(db.states())
    cols = [i for i, t in enumerate(preflight.catalog) if t.coefficient == "Cm"]
    m0 = np.unique(f["mach"])[3]
    rows = np.flatnonzero(np.isclose(f["mach"], m0))
    A = B[np.ix_(rows, cols)]
    A = A[:, np.any(A != 0, axis=0)]
    coef, *_ = np.linalg.lstsq(A, db.frame["Cm"].to_numpy()[rows], rcond=None)
    np.testing.assert_allclose(pred[rows, COEFFICIENTS.index("Cm")], A @ coef, atol=1e-10)
    assert np.max(np.abs(pred[rows, 4] - db.frame["Cm"].to_numpy()[rows])) > 1e-3   # the wiggle stays out


def test_a_mach_dependence_eq16_cannot_follow_shows_as_the_mach_law_limit(preflight, model_db):
    """C_L's alpha derivative with a sharp oscillation in Mach: each Mach number alone is still
    in the basis (basis limit ~0), Eq. 16 cannot follow it, and the report says so."""
    f = model_db.frame
    a, m = f["alpha_rad"].to_numpy(), f["mach"].to_numpy()
    span = np.ptp(f["CL"])
    extra = 0.25 * span * np.sin(2 * np.pi * m / 0.2) * np.sin(a) * np.cos(a) / np.max(np.abs(np.sin(a) * np.cos(a)))
    rep = model_limits(_with(model_db, "CL", extra), preflight, max_nfev=20)
    assert rep.basis_max_pct["CL"] < 0.5
    assert rep.mach_law_max_pct["CL"] > 4.0
    assert "Eq. 16 cannot follow" in rep.verdicts()["CL"]


def test_on_the_shipped_database_the_errors_are_ordered(preflight, shipped_db):
    rep = model_limits(shipped_db, preflight, max_nfev=10)
    for c in COEFFICIENTS:
        assert rep.basis_rms_pct[c] <= rep.mach_law_rms_pct[c] + 1e-9 <= rep.achieved_rms_pct[c] + 2e-9, c
    text = rep.markdown()
    assert text.count("\n| C") >= 6 and "where the error lies" in text
    assert set(rep.as_dict()) == set(COEFFICIENTS)


def test_the_residual_map_has_a_panel_per_coefficient(preflight, shipped_db):
    fig = plot_residual_map(shipped_db, preflight)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert len(titles) == 6 and all("bound" in t for t in titles)
    import matplotlib.pyplot as plt

    plt.close(fig)


def _small_database(db: AeroDatabase, folder, machs=4) -> AeroDatabase:
    """The shipped database at ``machs`` of its Mach numbers (every sweep), saved to ``folder``."""
    import copy

    meta = copy.deepcopy(db.meta)
    f = db.frame
    keep = np.unique(f["mach"])[:: max(len(np.unique(f["mach"])) // machs, 1)][:machs]
    for grid in meta["sweeps"].values():
        grid["mach"] = [m for m in grid["mach"] if np.any(np.isclose(m, keep))]
    small = AeroDatabase(f[np.isin(np.round(f["mach"], 9), np.round(keep, 9))].reset_index(drop=True), meta, "small")
    small.save(folder)
    return AeroDatabase.load(folder)


def test_identify_preflight_writes_the_limits(shipped_db, tmp_path):
    import json

    from aerosim.cli import main

    _small_database(shipped_db, tmp_path / "adb", machs=2)
    out = tmp_path / "fit"
    assert main(["identify", "preflight", "--adb", str(tmp_path / "adb"), "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert {"limits.md", "residual_map.png"} <= set(summary["outputs"])
    assert (out / "residual_map.png").stat().st_size > 10_000
    for c in COEFFICIENTS:
        lim = summary["limits"][c]
        assert lim["basis_limit_pct"]["rms"] <= lim["mach_law_limit_pct"]["rms"] <= lim["achieved_pct"]["rms"] + 1e-9
        assert lim["achieved_pct"]["max"] == pytest.approx(summary["fit_error_pct"][c]["max"], abs=1e-3)
    assert "where the error lies" in (out / "limits.md").read_text()
    assert summary["fit"] == "map" and summary["converged"]   # the converged MAP fit is the default


def test_identify_preflight_plain_is_the_earlier_fit_and_refuses_select(shipped_db, tmp_path, capsys):
    import json

    from aerosim.cli import main

    _small_database(shipped_db, tmp_path / "adb", machs=2)
    out = tmp_path / "plain"
    assert main(["identify", "preflight", "--adb", str(tmp_path / "adb"), "--plain", "--no-limits",
                 "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["fit"] == "plain"
    assert main(["identify", "preflight", "--adb", str(tmp_path / "adb"), "--plain", "--select",
                 "--out", str(tmp_path / "both")]) != 0
    assert "cannot be used with --plain" in capsys.readouterr().err
    assert not (tmp_path / "both" / "params.json").exists()


@pytest.mark.slow
def test_identify_preflight_without_the_limits(shipped_db, tmp_path):
    from aerosim.cli import main

    _small_database(shipped_db, tmp_path / "adb", machs=3)
    out = tmp_path / "fit"
    assert main(["identify", "preflight", "--adb", str(tmp_path / "adb"), "--no-limits", "--out", str(out)]) == 0
    assert (out / "params.json").exists() and not (out / "limits.md").exists()

"""Structure selection (issue 20, items 2 and 3): a second transonic feature (``<basis>#2``) and
``aerosim identify preflight --select``, checked against numpy formulae and databases written here."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from aerosim.adb import AeroDatabase
from aerosim.aero import AeroState, StructuredAeroModel
from aerosim.catalog import COEFFICIENTS
from aerosim.errors import VehicleError
from aerosim.params import ParameterSet
from aerosim.vehicle import Vehicle

ROOT = Path(__file__).resolve().parents[1]
C172 = ROOT / "aircraft" / "c172"
FTB1 = ROOT / "aircraft" / "ftb1"
#: Two Eq. 16 shapes that differ from each other and from the neutral one.
SHAPE_A = dict(m=0.8, eps=0.3, h1=0.2, h2=0.1, xi=2.5, g1=0.4, y1=1.5, g2=0.6, y2=2.0, h=12.0)
SHAPE_B = dict(m=2.0, eps=0.05, h1=0.0, h2=0.3, xi=4.0, g1=-0.3, y1=2.0, g2=0.2, y2=1.0, h=25.0)


def eq16(M, F0, Fsup, m, eps, h1, h2, xi, g1, y1, g2, y2, h):
    """Eq. 16-17 written out in numpy (tanh form), independently of aerosim.mach."""
    Hsub = (np.tanh(h * (1 - M)) + 1) / 2
    Hsup = (np.tanh(h * (M - 1)) + 1) / 2
    root = np.sqrt((eps + m * (1 + h1 * M ** 2 + h2 * M ** 3)) / (eps + m * np.abs(1 - M ** xi) ** 2))
    return F0 * Hsub * root + Fsup * Hsup * (1 + g1 * M ** y1) / (1 + g2 * M ** y2)


def doubled_aircraft(dest: Path) -> Path:
    """The c172 with C_m's alpha gain doubled (``uw#2``) and C_S's v w^3 term with a second feature."""
    shutil.copytree(C172, dest, dirs_exist_ok=True)
    text = (C172 / "vehicle.toml").read_text()
    (dest / "vehicle.toml").write_text(text.replace(
        "[propulsion]", '[model.terms]\nCS = ["vwww", "vwww#2"]\nCm = ["uw#2"]\n\n[propulsion]', 1))
    v = Vehicle.load(dest)
    for name in ("preflight.json", "prior.json"):
        p = v.parameters_for(ParameterSet.load(C172 / "params" / name))
        p.set_gain("CS.F_vwww", F0=1.5, Fsup=0.9, **SHAPE_A).set_gain("CS.F_vwww_2", F0=-0.4, Fsup=0.3, **SHAPE_B)
        p.set_gain("Cm.F_uw_2", F0=-0.2, Fsup=-0.1, **SHAPE_B)
        p.save(dest / "params" / name)
    return dest


def test_a_second_feature_is_a_second_eq16_gain_on_the_same_basis(tmp_path):
    ac = doubled_aircraft(tmp_path / "d")
    v = Vehicle.load(ac)
    assert v.terms == {"CS": ("vwww", "vwww#2"), "Cm": ("uw#2",)}
    p = ParameterSet.load(ac / "params" / "preflight.json")
    named = {t.name: t for t in p.catalog}
    assert named["Cm.F_uw_2"].basis == "uw" and named["CS.F_vwww_2"].basis == "vwww"
    assert "second transonic feature" in named["Cm.F_uw_2"].equation
    paper = StructuredAeroModel(ParameterSet.load(C172 / "params" / "preflight.json"))
    model = StructuredAeroModel(p)
    rng = np.random.default_rng(3)
    n = 200
    s = AeroState(mach=rng.uniform(0.05, 2.5, n), alpha=rng.uniform(-0.1, 0.3, n), beta=rng.uniform(-0.2, 0.2, n),
                  p_hat=0.0, q_hat=0.0, r_hat=0.0, alphadot_hat=0.0, betadot_hat=0.0, de=0.0, da=0.0, dr=0.0)
    got, base = model.coefficients(s), paper.coefficients(s)
    u, v_, w = np.cos(s.alpha) * np.cos(s.beta), np.sin(s.beta), np.sin(s.alpha) * np.cos(s.beta)
    cs = (eq16(s.mach, 1.5, 0.9, **SHAPE_A) + eq16(s.mach, -0.4, 0.3, **SHAPE_B)) * v_ * w ** 3
    np.testing.assert_allclose(got.CS - base.CS, cs, rtol=1e-9, atol=1e-13)
    np.testing.assert_allclose(got.Cm - base.Cm, eq16(s.mach, -0.2, -0.1, **SHAPE_B) * u * w, rtol=1e-9, atol=1e-13)
    names = ["CS.F_vwww_2.F0", "CS.F_vwww_2.xi", "Cm.F_uw_2.Fsup", "Cm.F_uw_2.m"]
    jac = model.jacobian(s, names).dense()
    for k, name in enumerate(names):
        up, dn = p.copy().set(name, p.value(name) + 1e-6), p.copy().set(name, p.value(name) - 1e-6)
        fd = (StructuredAeroModel(up).coefficients(s).as_array() - StructuredAeroModel(dn).coefficients(s).as_array()) / 2e-6
        np.testing.assert_allclose(jac[:, :, k], fd, rtol=1e-5, atol=1e-8)


@pytest.mark.parametrize("mode", ["analytic", "tabulated", "callback"])
def test_jsbsim_forms_of_a_second_feature_match_numpy(tmp_path, mode):
    from conftest import jsbsim_forms_match

    jsbsim_forms_match(doubled_aircraft(tmp_path / "t"), mode, tmp_path, ("CS.F_vwww_2.F0", "Cm.F_uw_2.F0"))


@pytest.mark.parametrize("terms, message", [
    ('CS = ["vwww#2"]', "doubles 'vwww', which is neither the paper's nor listed"),
    ('CS = ["ww#2"]', "a second feature needs a basis of CS"),
    ('Cm = ["uw#2", "uw#2"]', "lists a term twice"),
])
def test_a_bad_second_feature_is_refused_naming_the_field(tmp_path, terms, message):
    src = (C172 / "vehicle.toml").read_text().replace("[propulsion]", f"[model.terms]\n{terms}\n\n[propulsion]", 1)
    (tmp_path / "vehicle.toml").write_text(src)
    with pytest.raises(VehicleError, match=re.escape(message)):
        Vehicle.load(tmp_path)


# --------------------------------------------------------------------------- selection
def lifting_body_database() -> AeroDatabase:
    """The FTB1 stand-in's grid and values, departed from in two ways the paper's catalog cannot follow,
    written here in closed form (not by the structured model): sideslip derivatives cubic in alpha with a
    transonic hump (C_S, C_l, C_n), and a C_m alpha-derivative with two transonic features (a dip
    at Mach 0.92, a bump at 1.18)."""
    db = AeroDatabase.load(FTB1 / "adb")
    f = db.frame.copy()
    a, b, M = f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy(), f["mach"].to_numpy()
    deg = np.degrees(a)
    hump = 1 + 0.6 * np.exp(-((M - 1.05) / 0.15) ** 2)
    for c, k in (("CS", -0.006), ("Cl", -0.002), ("Cn", 0.0015)):   # per degree of sideslip
        f[c] = f[c] + k * (1 - 0.25 * deg + 0.035 * deg ** 2 - 0.0012 * deg ** 3) * hump * np.degrees(b)
    f["Cm"] = f["Cm"] + (0.5 * np.exp(-((M - 0.92) / 0.04) ** 2) - 0.4 * np.exp(-((M - 1.18) / 0.07) ** 2)) * np.sin(a)
    return AeroDatabase(f, db.meta, "lifting body (test)")


def test_candidates_keep_the_symmetry_in_beta_and_leave_out_the_papers():
    from aerosim.catalog import monomial_powers
    from aerosim.ident.selection import candidate_terms

    for c in COEFFICIENTS:
        keys = candidate_terms(c)
        assert keys and len(set(keys)) == len(keys)
        assert all(monomial_powers(k)[1] % 2 == (1 if c in ("CS", "Cl", "Cn") else 0) for k in keys), c
        assert not {"uv", "vw", "uu", "uw", "ww", "vv"} & set(keys)
    assert "vwww" in candidate_terms("Cl") and "vwww" not in candidate_terms("Cl", ("vwww",))


def test_selection_adds_the_cubic_terms_a_database_needs_and_nothing_where_it_does_not():
    """Terms only (no Mach-law step): the held-out error picks the sideslip terms that carry the cubic
    in alpha, and adds nothing to the coefficients the paper's catalog already follows."""
    from aerosim.ident.selection import select_terms

    prior = ParameterSet.load(FTB1 / "params" / "preflight.json")
    rep = select_terms(lifting_body_database(), prior, mach_law=False)
    for c in ("CS", "Cl", "Cn"):
        assert "vwww" in rep.terms[c], rep.terms
        assert rep.start_max_pct[c] > 10 and rep.final(c)[0] < 1.5, (c, rep.start_max_pct[c], rep.final(c))
        assert all(s.relative_crb <= 0.1 for s in rep.steps[c] if s.action == "add")
    for c in ("CD", "CL", "Cm"):
        assert c not in rep.terms
    assert rep.toml().startswith("[model.terms]\nCS = [")
    assert "held-out" in rep.markdown()


@pytest.mark.slow
def test_a_lifting_body_database_is_fitted_within_the_bounds_with_selection_and_not_without():
    """The issue's test: the paper's catalog misses the bounds by far; --select's structure meets
    them (3 % lateral, 4 % longitudinal)."""
    from aerosim.ident.limits import PAPER_BOUNDS_PCT
    from aerosim.ident.preflight import fit_preflight
    from aerosim.ident.selection import select_terms

    db = lifting_body_database()
    prior = ParameterSet.load(FTB1 / "params" / "prior.json")
    _, paper = fit_preflight(db, prior, regularise=True)
    rep = select_terms(db, prior)
    assert any(k.endswith("#2") for k in rep.terms.get("Cm", ())), rep.terms      # the Mach law, for C_m
    _, selected = fit_preflight(db, rep.apply(prior), drop=rep.dropped_gains)
    for c in ("CS", "Cl", "Cn", "Cm"):
        assert paper.max_error_pct[c] > PAPER_BOUNDS_PCT[c], (c, paper.max_error_pct[c])
    for c in COEFFICIENTS:
        assert selected.max_error_pct[c] <= PAPER_BOUNDS_PCT[c], (c, selected.max_error_pct[c])


def test_identify_preflight_select_writes_the_chosen_structure(tmp_path):
    """``--select`` on the lifting body at two Mach numbers (the Mach-law step needs six): the cubic
    terms chosen, said why in selection.md, the [model.terms] table written, the fit with them MAP."""
    import json

    from aerosim.cli import main

    db = lifting_body_database()
    f = db.frame
    keep = [0.5, 1.2]
    meta = {**db.meta, "sweeps": {n: {**g, "mach": [m for m in g["mach"] if np.any(np.isclose(m, keep))]}
                                  for n, g in db.meta["sweeps"].items()}}
    AeroDatabase(f[np.isin(np.round(f["mach"], 9), keep)].reset_index(drop=True), meta, "cut").save(tmp_path / "adb")
    out = tmp_path / "fit"
    assert main(["identify", "preflight", "--adb", str(tmp_path / "adb"), "--select", "--no-limits",
                 "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["fit"] == "map" and {"selection.md", "model_terms.toml"} <= set(summary["outputs"])
    assert "vwww" in summary["selection"]["CS"]["terms"]
    toml = (out / "model_terms.toml").read_text()
    assert toml.startswith("[model.terms]") and '"vwww"' in toml
    assert "held-out" in (out / "selection.md").read_text()
    fitted = ParameterSet.load(out / "params.json")
    assert "vwww" in fitted.terms["CS"]
    for c in ("CS", "Cl", "Cn"):
        assert summary["fit_error_pct"][c]["max"] < 3.0, summary["fit_error_pct"]


def test_the_database_fit_figure_uses_the_databases_own_mach_numbers():
    """A database without the figure's default Mach numbers (the Shuttle's grid has no 1.3) still
    gets a curve per panel: the nearest ones it has."""
    from aerosim.report import plot_database_fit

    db = lifting_body_database()
    keep = [0.5, 1.2]
    meta = {**db.meta, "sweeps": {n: {**g, "mach": [m for m in g["mach"] if np.any(np.isclose(m, keep))]}
                                  for n, g in db.meta["sweeps"].items()}}
    cut = AeroDatabase(db.frame[np.isin(np.round(db.frame["mach"], 9), keep)].reset_index(drop=True), meta, "cut")
    fig = plot_database_fit(cut, ParameterSet.load(FTB1 / "params" / "preflight.json"))
    assert [len(ax.lines) for ax in fig.axes] == [4, 4, 4]      # model line and database dots, per Mach
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_selection_drops_a_paper_term_the_database_holds_at_zero_and_the_fit_keeps_it_there():
    """A database made by the structured model with the sideslip drag gain (C_D's v^2 term) set to
    zero: --select drops that paper term (its gain is not determined: sigma/|gain| far above 10 %,
    and the held-out error does not rise without it), the fit holds it at zero and not free; with
    the gain at its preflight value the term is kept. Terms no sweep excites (alpha-dot) are kept."""
    from conftest import database_from_model

    from aerosim.ident.preflight import fit_preflight
    from aerosim.ident.selection import select_terms

    shipped = AeroDatabase.load(FTB1 / "adb")
    pre = ParameterSet.load(FTB1 / "params" / "preflight.json")
    stand_in = AeroDatabase(shipped.frame[np.isin(np.round(shipped.frame["mach"], 9), [0.6, 0.95, 1.1, 1.5, 2.0])]
                            .reset_index(drop=True), shipped.meta, "cut")
    zero = pre.copy().set_gain("CD.F_vv", F0=0.0, Fsup=0.0)
    rep = select_terms(database_from_model(zero, stand_in), pre, mach_law=False)
    assert "CD.F_vv" in rep.dropped.get("CD", ()), rep.dropped
    assert not any("alphadot" in g or "_ad" in g for g in rep.dropped_gains)
    step = next(s for s in rep.steps["CD"] if s.action == "drop" and s.term == "vv")
    assert step.relative_crb > 0.1 and "not determined" in step.reason
    fitted, _ = fit_preflight(database_from_model(zero, stand_in), rep.apply(pre), shapes=False, starts=1,
                              drop=rep.dropped_gains)
    gi = fitted.gain_names.index("CD.F_vv")
    assert fitted.values[gi, 0] == fitted.values[gi, 6] == 0.0 and not fitted.free[gi].any()
    kept = select_terms(database_from_model(pre, stand_in), pre, mach_law=False)
    assert "CD.F_vv" not in kept.dropped_gains
    with pytest.raises(Exception, match="cannot drop CD.F_nope"):
        fit_preflight(stand_in, pre, drop=["CD.F_nope"])

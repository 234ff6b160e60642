"""The structured model (Eq. 14-31): hand values, exact identities, symmetry, Jacobian, frames."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from aerosim import AeroState, ParameterSet, StructuredAeroModel, wind_to_body
from aerosim.aero import STATE_FIELDS
from aerosim.catalog import CATALOG, COEFFICIENTS, GAIN_INDEX, LATERAL, LONGITUDINAL, terms_of
from aerosim.errors import StateError


def state(**kw) -> AeroState:
    base = {f: 0.0 for f in STATE_FIELDS}
    base["mach"] = 0.5
    base.update(kw)
    return AeroState(**{k: np.atleast_1d(v) for k, v in base.items()})


def constant_gain_set(values: dict[str, float]) -> ParameterSet:
    """Gains equal to F0 exactly below M = 1: neutral shape (m = 0), F0 = Fsup, h = 50.

    With F0 = Fsup the blend of Eq. 16 is F0 (H_sub + H_sup) = F0 at every Mach.
    """
    p = ParameterSet.zeros()
    for gain, v in values.items():
        p.set_gain(gain, F0=v, Fsup=v, h=50.0)
    return p


def test_catalog_matches_terms_note():
    # ../shared/notes/terms.md: 17 longitudinal gains (16 rows, F_a3/F_r3 split), 14 lateral ones
    for c in LONGITUDINAL:
        assert len(terms_of(c)) == 17
    for c in LATERAL:
        assert len(terms_of(c)) == 14
    assert len(CATALOG) == 3 * 17 + 3 * 14
    # Table 1 numbering: 1 uu, 2 uw, 3 ww, 5 uq, 9 delta_e
    for c in LONGITUDINAL:
        numbers = {t.number: t.gain for t in terms_of(c)}
        assert (numbers[1], numbers[2], numbers[3], numbers[5], numbers[9]) == \
            ("F_uu", "F_uw", "F_ww", "G_uq", "F_e1")
    assert terms_of("CD")[10].basis == "de2" and terms_of("CL")[10].basis == "de3"
    assert terms_of("Cl")[4].gain == "G_vq" and "G^l_vq" in terms_of("Cl")[4].note


def test_hand_computed_eq20_21():
    """C_D and C_l of Eq. 20-21 at one state, computed by hand from the printed equations."""
    g = {"CD.F_uu": 0.05, "CD.F_uw": 0.1, "CD.F_ww": 2.0, "CD.F_vv": 0.5, "CD.G_uq": 0.3,
         "CD.G_wq": -0.2, "CD.G_vr": 0.7, "CD.G_vp": -0.4,
         "Cl.F_uv": -0.04, "Cl.F_vw": -0.05, "Cl.G_up": -0.3, "Cl.G_ur": 0.1, "Cl.G_vq": 0.2,
         "Cl.G_wp": 0.05, "Cl.G_wr": 0.15}
    model = StructuredAeroModel(constant_gain_set(g))
    a, b, p, q, r = 0.2, -0.1, 0.03, -0.02, 0.05
    c = model.coefficients(state(alpha=a, beta=b, p_hat=p, q_hat=q, r_hat=r))
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    CD = ((0.05 * ca**2 + 0.1 * ca * sa + 2.0 * sa**2) * cb**2 + 0.5 * sb**2
          + (0.3 * ca * cb + -0.2 * sa * cb) * q + (0.7 * r + -0.4 * p) * sb)
    Cl = ((-0.04 * ca + -0.05 * sa) * sb * cb + (-0.3 * p + 0.1 * r) * ca * cb + 0.2 * sb * q
          + (0.05 * p + 0.15 * r) * sa * cb)
    assert c.CD[0] == pytest.approx(CD, rel=1e-14)
    assert c.Cl[0] == pytest.approx(Cl, rel=1e-14)
    for name in ("CS", "CL", "Cm", "Cn"):
        assert c[name][0] == 0.0


def test_hand_computed_unsteady_and_controls():
    """Eq. 24/27/28 and Eq. 29/30 at one state."""
    g = {"CL.A_1": 0.4, "CL.A_2": 1.1, "CL.B_1": 0.3, "CL.B_3": -0.2,
         "CL.F_e1": 1.5, "CL.F_e2": -0.5, "CL.F_e3": -1.0, "CL.F_a3": -0.2, "CL.F_r3": 0.1,
         "Cn.B_2": -0.07, "Cn.F_a1": 0.003, "Cn.F_a2": 0.01, "Cn.F_a3": 0.02,
         "Cn.F_r1": -0.035, "Cn.F_r2": 0.004, "Cn.F_r3": 0.01}
    model = StructuredAeroModel(constant_gain_set(g))
    a, b, ad, bd, de, da, dr = 0.15, 0.05, 0.02, -0.01, -0.1, 0.07, -0.12
    c = model.coefficients(state(alpha=a, beta=b, alphadot_hat=ad, betadot_hat=bd, de=de, da=da, dr=dr))
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    CL = ((0.4 * sa + 1.1 * ca) * cb * ad + (0.3 * ca * sb + -0.2 * sa * sb) * bd
          + 1.5 * de + -0.5 * de * a + -1.0 * de**3 + -0.2 * da**2 + 0.1 * dr**2)
    Cn = (-0.07 * cb * bd + 0.003 * da + 0.01 * da * a + 0.02 * da * abs(da)
          + -0.035 * dr + 0.004 * dr * a + 0.01 * dr * abs(dr))
    assert c.CL[0] == pytest.approx(CL, rel=1e-14)
    assert c.Cn[0] == pytest.approx(Cn, rel=1e-14)


def _d(model, coef, field, h=1e-6, order=1, **base):
    """Central finite difference of a coefficient w.r.t. one state field (order 1 or 2)."""
    f = lambda x: float(model.coefficients(state(**dict(base, **{field: x})))[coef][0])  # noqa: E731
    x0 = base.get(field, 0.0)
    if order == 1:
        return (f(x0 + h) - f(x0 - h)) / (2 * h)
    return (f(x0 + h) - 2 * f(x0) + f(x0 - h)) / h**2


@pytest.mark.parametrize("mach", [0.3, 0.95, 1.4])
def test_identities_at_zero_state(preflight_model, mach):
    """Eq. 18-19 and 26, 29-30 at alpha = beta = p = q = r = 0, by numerical differentiation."""
    m = preflight_model
    gains = m.gains([mach])[0]
    G = lambda name: gains[GAIN_INDEX[name]]  # noqa: E731
    tol = dict(rel=1e-6, abs=1e-9)  # central differences with h = 1e-6: O(h^2) + round-off 1e-10
    for c in LONGITUDINAL:
        c0 = float(m.coefficients(state(mach=mach))[c][0])
        assert c0 == pytest.approx(G(f"{c}.F_uu"), rel=1e-14)                        # C = F_uu
        assert _d(m, c, "alpha", mach=mach) == pytest.approx(G(f"{c}.F_uw"), **tol)  # dC/da = F_uw
        assert _d(m, c, "alpha", h=1e-4, order=2, mach=mach) == pytest.approx(
            2 * (G(f"{c}.F_ww") - G(f"{c}.F_uu")), rel=1e-5, abs=1e-6)               # d2C/da2
        assert _d(m, c, "beta", h=1e-4, order=2, mach=mach) == pytest.approx(
            2 * (G(f"{c}.F_vv") - G(f"{c}.F_uu")), rel=1e-5, abs=1e-6)               # d2C/db2
        assert _d(m, c, "q_hat", mach=mach) == pytest.approx(G(f"{c}.G_uq"), **tol)
        assert _d(m, c, "alphadot_hat", mach=mach) == pytest.approx(G(f"{c}.A_2"), **tol)
        assert _d(m, c, "de", mach=mach) == pytest.approx(G(f"{c}.F_e1"), **tol)
        assert _d(m, c, "beta", mach=mach) == pytest.approx(0.0, abs=1e-9)           # even in beta
    for c in LATERAL:
        assert float(m.coefficients(state(mach=mach))[c][0]) == 0.0
        assert _d(m, c, "beta", mach=mach) == pytest.approx(G(f"{c}.F_uv"), **tol)   # dC/db = F_uv
        assert _d(m, c, "p_hat", mach=mach) == pytest.approx(G(f"{c}.G_up"), **tol)
        assert _d(m, c, "r_hat", mach=mach) == pytest.approx(G(f"{c}.G_ur"), **tol)
        assert _d(m, c, "betadot_hat", mach=mach) == pytest.approx(G(f"{c}.B_2"), **tol)
        assert _d(m, c, "da", mach=mach) == pytest.approx(G(f"{c}.F_a1"), **tol)
        assert _d(m, c, "dr", mach=mach) == pytest.approx(G(f"{c}.F_r1"), **tol)
        assert _d(m, c, "alphadot_hat", mach=mach) == 0.0                            # Eq. 27


def test_identities_of_cross_terms(random_model):
    """Mixed derivatives at the zero state pick single gains (Eq. 19): d2C/(da dq) = G_wq, etc."""
    m = random_model
    mach = 0.7
    gains = m.gains([mach])[0]
    G = lambda name: gains[GAIN_INDEX[name]]  # noqa: E731
    h = 1e-4

    def mixed(c, f1, f2):
        v = lambda a, b: float(m.coefficients(state(mach=mach, **{f1: a, f2: b}))[c][0])  # noqa: E731
        return (v(h, h) - v(h, -h) - v(-h, h) + v(-h, -h)) / (4 * h * h)

    assert mixed("CL", "alpha", "q_hat") == pytest.approx(G("CL.G_wq"), rel=1e-5)
    assert mixed("Cm", "beta", "r_hat") == pytest.approx(G("Cm.G_vr"), rel=1e-5)
    assert mixed("Cn", "alpha", "p_hat") == pytest.approx(G("Cn.G_wp"), rel=1e-5)
    assert mixed("Cl", "beta", "q_hat") == pytest.approx(G("Cl.G_vq"), rel=1e-5)
    assert mixed("CS", "alpha", "beta") == pytest.approx(G("CS.F_vw"), rel=1e-5)
    assert mixed("CL", "alpha", "alphadot_hat") == pytest.approx(G("CL.A_1"), rel=1e-5)
    assert mixed("CD", "beta", "betadot_hat") == pytest.approx(G("CD.B_1"), rel=1e-5)
    assert mixed("CL", "alpha", "de") == pytest.approx(G("CL.F_e2"), rel=1e-5)
    assert mixed("Cl", "alpha", "da") == pytest.approx(G("Cl.F_a2"), rel=1e-5)


states_strategy = st.fixed_dictionaries({
    "mach": st.floats(0.05, 2.5), "alpha": st.floats(-0.3, 0.5), "beta": st.floats(-0.2, 0.2),
    "p_hat": st.floats(-0.05, 0.05), "q_hat": st.floats(-0.05, 0.05), "r_hat": st.floats(-0.05, 0.05),
    "alphadot_hat": st.floats(-0.05, 0.05), "betadot_hat": st.floats(-0.05, 0.05),
    "de": st.floats(-0.4, 0.4), "da": st.floats(-0.4, 0.4), "dr": st.floats(-0.35, 0.35),
})
MIRRORED = ("beta", "p_hat", "r_hat", "betadot_hat", "da", "dr")


@settings(max_examples=150, deadline=None)
@given(s=states_strategy)
def test_symmetry_longitudinal_even_lateral_odd(random_model, s):
    """Sec. III.A: mirror beta, p, r, betadot, delta_a, delta_r -> C_D, C_L, C_m unchanged,
    C_S, C_l, C_n negated. Holds for any parameter values: the random set has every gain on."""
    mirrored = dict(s, **{k: -s[k] for k in MIRRORED})
    c1 = random_model.coefficients(state(**s)).as_array()[0]
    c2 = random_model.coefficients(state(**mirrored)).as_array()[0]
    for i, c in enumerate(COEFFICIENTS):
        sign = 1.0 if c in LONGITUDINAL else -1.0
        assert c2[i] == pytest.approx(sign * c1[i], rel=1e-12, abs=1e-13), c


@settings(max_examples=100, deadline=None)
@given(s=states_strategy)
def test_single_state_path_equals_batch(random_model, s):
    one = random_model.coefficients_one(**s)
    batch = random_model.coefficients(state(**s)).as_array()[0]
    np.testing.assert_allclose(one, batch, rtol=1e-13, atol=1e-14)


def test_contributions_sum_to_coefficients(random_model):
    rng = np.random.default_rng(3)
    s = AeroState(**{f: rng.uniform(0.05, 0.3, 3000) for f in STATE_FIELDS})
    contrib = random_model.contributions(s)
    c = random_model.coefficients(s)
    for i, coef in enumerate(COEFFICIENTS):
        cols = [k for k, t in enumerate(CATALOG) if t.coefficient == coef]
        np.testing.assert_allclose(contrib[:, cols].sum(axis=1), c.as_array()[:, i], rtol=1e-12, atol=1e-14)
    df = random_model.contributions_frame(s)
    assert list(df.columns)[:2] == ["CD.F_uu", "CD.F_uw"]


def test_jacobian_matches_finite_differences(random_params):
    rng = np.random.default_rng(5)
    s = AeroState(**{f: rng.uniform(0.05, 0.3, 40) for f in STATE_FIELDS})
    s.mach[:] = rng.uniform(0.3, 2.0, 40)
    model = StructuredAeroModel(random_params)
    names = [f"{t.name}.{p}" for t in CATALOG[::7] for p in ("F0", "eps", "xi", "Fsup", "y2", "h")]
    jac = model.jacobian(s, names)
    assert jac.values.shape == (40, len(names))
    dense = jac.dense()
    for k, name in enumerate(names):
        v0 = random_params.value(name)
        h = 1e-6 * max(1.0, abs(v0))
        hi = StructuredAeroModel(random_params.copy().set(name, v0 + h)).coefficients(s).as_array()
        lo = StructuredAeroModel(random_params.copy().set(name, v0 - h)).coefficients(s).as_array()
        fd = (hi - lo) / (2 * h)
        np.testing.assert_allclose(dense[:, :, k], fd, rtol=1e-6, atol=1e-8, err_msg=name)


def test_jacobian_defaults_to_free_parameters(preflight_model):
    s = state(alpha=0.1, q_hat=0.01)
    jac = preflight_model.jacobian(s)
    assert jac.names == preflight_model.params.free_names
    block, names = jac.of("Cm")
    assert all(n.startswith("Cm.") for n in names) and block.shape == (1, len(names))


def test_wind_to_body():
    """L_BW of Eq. 9's conversion: identities at alpha = beta = 0 and at alpha = 90 deg, norm kept."""
    CX, CY, CZ = wind_to_body(0.1, 0.2, 0.5, 0.0, 0.0)
    assert (CX, CY, CZ) == (-0.1, -0.2, -0.5)
    CX, CY, CZ = wind_to_body(0.1, 0.0, 0.5, math.pi / 2, 0.0)
    assert CX == pytest.approx(0.5) and CZ == pytest.approx(-0.1)  # lift points forward at 90 deg
    rng = np.random.default_rng(2)
    w = rng.normal(size=(3, 50))
    a, b = rng.uniform(-1, 1, 50), rng.uniform(-0.5, 0.5, 50)
    body = np.array(wind_to_body(*w, a, b))
    np.testing.assert_allclose(np.linalg.norm(body, axis=0), np.linalg.norm(w, axis=0), rtol=1e-12)


def test_bad_states_are_refused():
    with pytest.raises(StateError, match="'alpha' not finite at row 1"):
        AeroState.from_mapping({"mach": [0.5, 0.6], "alpha": [0.1, np.nan]})
    with pytest.raises(StateError, match="'mach' negative"):
        AeroState.from_mapping({"mach": [-0.5], "alpha": [0.1]})
    with pytest.raises(StateError, match="'beta' has 3 values, expected 2"):
        AeroState.from_mapping({"mach": [0.5, 0.6], "alpha": [0.1, 0.2], "beta": [0, 0, 0]})
    with pytest.raises(StateError, match="'mach' missing"):
        AeroState.from_mapping({"alpha": [0.1]})


def test_from_dimensional_uses_reference_length():
    s = AeroState.from_dimensional(0.8, 0.1, 0.0, 0.2, 0.1, -0.1, 0.05, 0.0, tas=250.0, length=8.0)
    assert s.q_hat[0] == pytest.approx(0.1 * 8.0 / 250.0)
    assert s.alphadot_hat[0] == pytest.approx(0.05 * 8.0 / 250.0)

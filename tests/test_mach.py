"""Eq. 16-17: the Mach characteristic function, its derivatives, limits and validation."""

from __future__ import annotations

import cmath

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from aerosim.errors import ParameterError
from aerosim.mach import (PARAM_NAMES, GainSet, check_mach_parameters, mach_function,
                          mach_function_jacobian)


def eq16_reference(M, F0, m, eps, h1, h2, xi, Fsup, g1, y1, g2, y2, h):
    """Eq. 16 with Eq. 17 written straight from the paper, scalar, complex-safe (for complex step).

    |1 - M^xi|^2 is written (1 - M^xi)^2, equal for real arguments and analytic for complex step.
    """
    Hsub = (cmath.tanh(h * (1 - M)) + 1) / 2
    Hsup = (cmath.tanh(h * (M - 1)) + 1) / 2
    sub = F0 * Hsub * cmath.sqrt(eps + m * (1 + h1 * M**2 + h2 * M**3)) / cmath.sqrt(eps + m * (1 - M**xi) ** 2)
    sup = Fsup * Hsup * (1 + g1 * M**y1) / (1 + g2 * M**y2)
    return sub + sup


valid_theta = st.tuples(
    st.floats(-5, 5), st.floats(0.0, 2.0), st.floats(0.05, 2.0), st.floats(-0.2, 0.5),
    st.floats(0.0, 0.3), st.floats(0.8, 4.0), st.floats(-5, 5), st.floats(-0.3, 1.0),
    st.floats(0.3, 4.0), st.floats(0.0, 1.5), st.floats(0.3, 4.0), st.floats(1.0, 20.0),
)


@settings(max_examples=200, deadline=None)
@given(theta=valid_theta, M=st.floats(0.01, 3.0))
def test_eq16_value_matches_reference(theta, M):
    try:
        check_mach_parameters(np.array(theta))
    except ParameterError:
        return  # the strategy can draw a numerator <= 0 (h1 < 0); those are refused, tested below
    ref = eq16_reference(M, *theta).real
    got = float(mach_function(M, np.array(theta)))
    assert got == pytest.approx(ref, rel=1e-12, abs=1e-14)


@settings(max_examples=200, deadline=None)
@given(theta=valid_theta, M=st.floats(0.01, 3.0))
def test_eq16_analytic_derivatives_match_complex_step(theta, M):
    theta = np.array(theta)
    try:
        check_mach_parameters(theta)
    except ParameterError:
        return
    _, jac = mach_function_jacobian(M, theta)
    step = 1e-30
    for k, name in enumerate(PARAM_NAMES):
        pert = theta.astype(complex)
        pert[k] += 1j * step
        cs = eq16_reference(M, *pert).imag / step
        # complex step is exact to round-off; the tolerance covers cancellation in jac terms
        assert jac[k] == pytest.approx(cs, rel=1e-8, abs=1e-11), name


def test_vectorised_shapes_and_gainset_agree():
    rng = np.random.default_rng(1)
    theta = np.tile([1.0, 1.0, 0.5, 0.1, 0.05, 2.0, -0.7, 0.2, 1.5, 0.5, 2.0, 8.0], (7, 1))
    theta[:, 0] = rng.normal(size=7)
    theta[3, 0] = 0.0  # a gain without subsonic part
    theta[4, 6] = 0.0  # a gain without supersonic part
    M = rng.uniform(0, 3, 2500)  # more than one chunk
    v = mach_function(M, theta)
    assert v.shape == (2500, 7)
    v2, jac = mach_function_jacobian(M, theta)
    assert jac.shape == (2500, 7, 12)
    np.testing.assert_allclose(GainSet(theta).values(M), v2, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(v, v2, rtol=1e-14, atol=1e-15)
    for j in range(7):
        np.testing.assert_allclose(mach_function(M, theta[j]), v[:, j], rtol=1e-14, atol=1e-15)


THETA = dict(F0=0.8, m=1.0, eps=0.5, h1=0.2, h2=0.1, xi=2.0, Fsup=1.7, g1=0.3, y1=1.5, g2=0.6, y2=2.0, h=10.0)
T = np.array([THETA[k] for k in PARAM_NAMES])


def test_limit_low_mach_is_F0():
    # Eq. 16 at M -> 0: the root tends to sqrt(eps+m)/sqrt(eps+m) = 1, H_sub(0) = (tanh h + 1)/2,
    # which for h = 10 differs from 1 by 2e-9: F -> F0 to that order.
    assert float(mach_function(1e-9, T)) == pytest.approx(THETA["F0"], rel=1e-8)
    assert float(mach_function(0.0, T)) == pytest.approx(THETA["F0"], rel=1e-8)


def test_limit_high_mach_is_supersonic_law():
    # H_sub(3) = (tanh(-20) + 1)/2 ~ 4e-18: only the supersonic law of Eq. 16 remains.
    M = 3.0
    law = THETA["Fsup"] * (1 + THETA["g1"] * M ** THETA["y1"]) / (1 + THETA["g2"] * M ** THETA["y2"])
    assert float(mach_function(M, T)) == pytest.approx(law, rel=1e-14)


def test_smooth_through_mach_one():
    d = 1e-5
    M = np.array([1 - 2 * d, 1 - d, 1.0, 1 + d, 1 + 2 * d])
    f = mach_function(M, T)
    left = (f[2] - f[0]) / (2 * d)
    right = (f[4] - f[2]) / (2 * d)
    assert np.all(np.isfinite(f))
    assert left == pytest.approx(right, rel=1e-3)  # no kink: one-sided slopes agree
    _, jac = mach_function_jacobian(M, T)
    assert np.all(np.isfinite(jac))


def test_derivatives_finite_at_zero_mach():
    _, jac = mach_function_jacobian(0.0, T)
    assert np.all(np.isfinite(jac))
    assert jac[PARAM_NAMES.index("xi")] == 0.0  # M^xi ln M -> 0


@pytest.mark.parametrize("changes, message", [
    (dict(eps=0.0), "Mach 1.000"),                       # denominator vanishes at M = 1
    (dict(m=-0.2, eps=0.1), "Mach"),                     # numerator eps + m(...) < 0
    (dict(h1=-1.0), "not real"),                         # numerator < 0 at high Mach
    (dict(g2=-0.5, y2=1.0), "supersonic denominator"),   # 1 + g2 M vanishes at M = 2
    (dict(xi=0.0), "xi"),
    (dict(y1=-1.0), "y1"),
    (dict(h=0.0), "sharpness"),
    (dict(F0=float("nan")), "not finite"),
])
def test_invalid_parameters_are_refused_naming_gain_and_mach(changes, message):
    theta = dict(THETA, **changes)
    with pytest.raises(ParameterError) as err:
        check_mach_parameters(np.array([[theta[k] for k in PARAM_NAMES]]), names=["CL.F_uw"])
    assert "CL.F_uw" in str(err.value)
    assert message in str(err.value)


def test_numerator_interior_minimum_found():
    # eps + m(1 + h1 M^2 + h2 M^3) with h1 = -2, h2 = 0.9: minimum at M = 2*2/(3*0.9) = 1.48,
    # value 0.1 + 1 - 4.38 + 2.92 < 0 -- between grid points of a coarse check it must still be seen.
    theta = dict(THETA, eps=0.1, h1=-2.0, h2=0.9)
    with pytest.raises(ParameterError, match=r"Mach 1\.4"):
        check_mach_parameters(np.array([theta[k] for k in PARAM_NAMES]), names=["CD.F_uu"])

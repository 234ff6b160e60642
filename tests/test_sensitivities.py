"""The candidate fits' sensitivities (aerosim.gap.which._Sensitivities, fit_candidate).

Checked against scipy's own finite differences (``approx_derivative``, the code ``least_squares``
runs with ``jac="2-point"``), against the secant condition Broyden's update must satisfy, and, for
a whole fit, against scipy's ``least_squares`` run to convergence on the same problem (a
first-order-lag step response, non-linear in its time constant). No replay is involved: the
problem is a stand-in with the interface ``fit_candidate`` uses."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.optimize._numdiff import approx_derivative

from aerosim.gap.candidates import Candidate, CandidateParameter
from aerosim.gap.which import BROYDEN_MISPREDICTION, _Sensitivities, fit_candidate


def _curve(z):
    z = np.asarray(z, float)
    t = np.linspace(0.0, 3.0, 40)
    return np.concatenate([np.sin(z[0] * t) + z[1] ** 2 * t, np.exp(-0.3 * z[0] * z[1] * t)])


@pytest.mark.parametrize("z", [[0.3, -0.7], [2.6, 0.1], [-2.8, 2.9]])
def test_the_finite_differences_are_scipys_two_point_with_unit_steps(z):
    """At an interior point and next to a bound (where the step must turn back), the same
    Jacobian as scipy's ``2-point`` with ``abs_step=1`` and the same bounds."""
    lb, ub = np.array([-3.0, -1.0]), np.array([3.0, 3.0])
    sens = _Sensitivities(_curve, lb, ub, broyden=False)
    J = sens(np.array(z))
    ref = approx_derivative(_curve, np.array(z, float), method="2-point", abs_step=1.0, bounds=(lb, ub))
    np.testing.assert_allclose(J, ref, rtol=1e-12, atol=1e-12)
    assert sens.differenced == 1


def test_a_broyden_update_satisfies_the_secant_condition_and_restarts_when_it_mispredicts():
    calls = []

    def f(z):
        calls.append(np.array(z))
        return _curve(z)

    lb, ub = np.full(2, -10.0), np.full(2, 10.0)
    sens = _Sensitivities(f, lb, ub, broyden=True)
    z0, z1 = np.array([0.3, 0.4]), np.array([0.32, 0.41])
    J0 = sens(z0).copy()
    n = len(calls)
    J1 = sens(z1)
    assert len(calls) - n == 2                     # f(z1) and f(z0) again: no new differences
    np.testing.assert_allclose(J1 @ (z1 - z0), _curve(z1) - _curve(z0), rtol=1e-10, atol=1e-13)
    assert sens.differenced == 1 and not np.allclose(J1, J0)
    # a long step the linearisation cannot predict: finite differences again
    z2 = np.array([4.0, -3.0])
    y = _curve(z2) - _curve(z1)
    assert np.linalg.norm(y - J1 @ (z2 - z1)) > BROYDEN_MISPREDICTION * np.linalg.norm(y)
    J2 = sens(z2)
    assert sens.differenced == 2
    np.testing.assert_allclose(J2, approx_derivative(_curve, z2, method="2-point", abs_step=1.0, bounds=(lb, ub)),
                               rtol=1e-12, atol=1e-12)


class _StepResponse:
    """A fit problem with the interface of :class:`aerosim.gap.which.Problem`: the residual of a
    first-order lag's response to a step (gain, time constant) against a noisy measured one."""

    vehicle = None

    def __init__(self, seed=3):
        rng = np.random.default_rng(seed)
        self.t = np.linspace(0.0, 6.0, 300)
        self.y = self.model(np.array([1.7, 0.8])) + rng.normal(0.0, 0.02, self.t.size)
        self.evaluations = 0

    def model(self, theta):
        return theta[0] * (1.0 - np.exp(-self.t / theta[1]))

    def residual(self, theta):
        self.evaluations += 1
        return (self.model(theta) - self.y) / 0.02

    def effective_samples(self, r, rows):
        return float(rows.sum())


def _candidate():
    params = (CandidateParameter("gain", 1.0, 0.0, 5.0, 0.05, "-"),
              CandidateParameter("tau_s", 0.3, 0.05, 5.0, 0.02, "s"))
    return Candidate("step", "test", "first-order step response", params, build=lambda theta, vehicle: theta)


def test_a_broyden_fit_lands_on_the_converged_least_squares_solution_with_fewer_replays():
    """From a poor start, ``fit_candidate`` (Broyden) against scipy's ``least_squares`` to its
    tightest tolerances on the same residual: within 0.05 of the fit's own 1 sigma, that sigma
    within 5 % of the converged fit's, and fewer residual evaluations than the same fit on scipy's
    finite differences at every accepted step (measured: 9 against 21)."""
    cand = _candidate()
    rows = np.ones(300, bool)
    ref = least_squares(lambda th: _StepResponse().residual(th), cand.x0(None), bounds=(cand.lower, cand.upper),
                        xtol=1e-14, ftol=1e-14, gtol=1e-14)
    ref_std = np.sqrt(np.diag(np.linalg.inv(ref.jac.T @ ref.jac)) * 2 * ref.cost / (300 - 2))
    fits, cost = {}, {}
    for broyden in (True, False):
        problem = _StepResponse()
        fits[broyden] = fit_candidate(problem, cand, cand.x0(None), rows, cand.lower, cand.upper, max_iter=30,
                                      broyden=broyden)
        cost[broyden] = problem.evaluations
    fit = fits[True]
    assert np.all(np.abs(fit.theta - ref.x) < 0.05 * ref_std), (fit.theta, ref.x, ref_std)
    np.testing.assert_allclose(fit.std, ref_std, rtol=0.05)
    assert np.all(np.abs(fits[False].theta - ref.x) < 0.2 * ref_std)
    assert cost[True] < cost[False], cost
    # the Jacobian at the solution travels with the fit (for the next fold's start)
    assert fit.jacobian is not None and fit.jacobian.shape == (300, 2)


class _RidgeResponse(_StepResponse):
    """A lag seen for a fraction of its time constant: gain and time constant nearly collinear
    (the response is close to gain x t / tau), so the cost hardly changes along a ridge."""

    def __init__(self, seed=5):
        rng = np.random.default_rng(seed)
        self.t = np.linspace(0.0, 1.5, 300)
        self.channel = np.array(["y"] * self.t.size)
        self.y = self.model(np.array([2.0, 2.5])) + rng.normal(0.0, 0.02, self.t.size)
        self.scale = self.noise = np.full(self.t.size, 0.02)   # residual scale and sensor noise (SI)
        self.evaluations = 0

    def residual(self, theta):
        self.evaluations += 1
        return ((0.0 if theta is None else self.model(theta)) - self.y) / 0.02


def test_polishing_an_accepted_effect_reaches_the_converged_fit_of_each_fold():
    """``polish`` refits each fold from the fold solutions of a score at :data:`FIT_TOLERANCE` to
    :data:`POLISH_TOLERANCE`: every fold's parameters then within 0.05 of their 1 sigma of scipy's
    ``least_squares`` run to 1e-14 on that fold's rows, where the looser fits stopped further off
    along the ridge (measured: 0.0002 sigma polished, 1.05 sigma at the ranking's tolerance)."""
    from aerosim.gap.which import FIT_TOLERANCE, Folds, POLISH_TOLERANCE, polish, score_candidate

    assert POLISH_TOLERANCE < FIT_TOLERANCE
    problem = _RidgeResponse()
    params = (CandidateParameter("gain", 0.5, 0.0, 20.0, 0.05, "-"),
              CandidateParameter("tau_s", 0.5, 0.05, 20.0, 0.02, "s"))
    # both declared amplitudes, so that the polish refits both (a replay's residual is non-linear in
    # an effect's amplitudes too)
    cand = Candidate("ridge", "test", "a lag seen briefly", params, build=lambda theta, vehicle: theta,
                     linear=("gain", "tau_s"))
    a = np.floor(problem.t / 0.25).astype(int) % 2 == 0
    folds = Folds("blocks", [(a, ~a), (~a, a)], "test")
    r_base = problem.residual(None)
    args = (r_base, folds, None, (0.0, 1.5), 1)
    loose = score_candidate(problem, cand, *args)
    tight = polish(problem, cand, loose, *args)
    offsets = {}
    for name, score in (("loose", loose), ("tight", tight)):
        off = []
        for (rows, _), theta in zip(folds.pairs, score.fold_parameters):
            ref = least_squares(lambda th: problem.residual(th)[rows], cand.x0(None), bounds=(cand.lower, cand.upper),
                                xtol=1e-14, ftol=1e-14, gtol=1e-14)
            sd = np.sqrt(np.diag(np.linalg.inv(ref.jac.T @ ref.jac)) * 2 * ref.cost / (rows.sum() - 2))
            off.append(np.max(np.abs(np.array([theta["gain"], theta["tau_s"]]) - ref.x) / sd))
        offsets[name] = max(off)
    assert offsets["tight"] < 0.05, offsets
    assert offsets["loose"] > 2 * offsets["tight"], offsets
    assert tight.evaluations > loose.evaluations
    # a shape parameter (not an amplitude) is held at the fold solutions, with the looser fits' sigma
    shaped = Candidate("ridge", "test", "a lag seen briefly", params, build=lambda theta, vehicle: theta,
                       linear=("gain",))
    held = polish(problem, shaped, loose, *args)
    assert [d["tau_s"] for d in held.fold_parameters] == [d["tau_s"] for d in loose.fold_parameters]
    assert held.std["tau_s"] == loose.std["tau_s"]
    assert [d["gain"] for d in held.fold_parameters] != [d["gain"] for d in loose.fold_parameters]

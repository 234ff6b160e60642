"""The unscented Kalman filter of the two-step identification, on filterpy, with an RTS smoother.

:class:`BatchUKF` is filterpy's ``UnscentedKalmanFilter`` (Merwe scaled sigma points, its
unscented transform and cross-variance) with three changes a flight-path reconstruction needs:

* the process and measurement functions take **all sigma points at once** (an array of shape
  (2n+1, n)), so a 6-DoF model is evaluated as one numpy call per step instead of 2n+1 Python calls;
* the measurement vector may change from step to step (sensors at different rates): ``update``
  takes the measurement function, noise and residual function of the sensors present;
* a covariance that stops being symmetric positive definite is repaired — symmetrised, and its
  eigenvalues floored — with a :class:`CovarianceRepairWarning`, never a crash.

:meth:`BatchUKF.smooth` is the unscented Rauch-Tung-Striebel smoother (Särkkä 2008) over the
stored forward pass; the cross-covariances it needs are saved during ``predict``, so smoothing is
linear algebra only.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from filterpy.kalman import MerweScaledSigmaPoints, UnscentedKalmanFilter, unscented_transform


class CovarianceRepairWarning(RuntimeWarning):
    """A covariance matrix was not positive definite and was repaired."""


def repair_covariance(P: np.ndarray, floor: float = 1e-12, where: str = "") -> np.ndarray:
    """Symmetrise ``P``; if it is not positive definite, floor its eigenvalues (and warn)."""
    P = 0.5 * (P + P.T)
    try:
        np.linalg.cholesky(P)
        return P
    except np.linalg.LinAlgError:
        w, V = np.linalg.eigh(P)
        scale = max(float(np.max(np.abs(np.diag(P)))), 1.0)
        w = np.maximum(w, floor * scale)
        warnings.warn(f"covariance not positive definite{where}; eigenvalues floored at "
                      f"{floor * scale:.1e}", CovarianceRepairWarning, stacklevel=3)
        return (V * w) @ V.T


@dataclass
class ForwardPass:
    """What the forward filter stored for smoothing (arrays over the N steps)."""

    x: np.ndarray         # (N, n) posterior means
    P: np.ndarray         # (N, n, n) posterior covariances
    x_prior: np.ndarray   # (N, n) prior means (x_prior[k] predicted from k-1; x_prior[0] = x[0] before update)
    P_prior: np.ndarray   # (N, n, n)
    C: np.ndarray         # (N, n, n) cross-covariance of x[k-1] (posterior) and x_prior[k]


class BatchUKF(UnscentedKalmanFilter):
    """filterpy's UKF with batched sigma-point functions, variable measurements and PD repair.

    Parameters
    ----------
    dim_x : int
    fx_batch : callable(sigmas (2n+1, n), dt) -> (2n+1, n)
    Q : (n, n) process noise per step
    alpha, beta, kappa : Merwe sigma-point parameters
    residual_x : callable(a, b) for states with angles (default a - b); must broadcast over rows
    """

    def __init__(self, dim_x: int, fx_batch, Q: np.ndarray, dt: float, alpha: float = 1e-3,
                 beta: float = 2.0, kappa: float = 0.0, residual_x=None):
        points = MerweScaledSigmaPoints(dim_x, alpha=alpha, beta=beta, kappa=kappa,
                                        subtract=residual_x or np.subtract)
        super().__init__(dim_x=dim_x, dim_z=1, dt=dt, hx=None, fx=None, points=points,
                         residual_x=residual_x)
        self.fx_batch = fx_batch
        self.Q = np.asarray(Q, float)
        self._resx = residual_x or np.subtract
        self.repairs = 0

    def _repaired(self, P, where):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", CovarianceRepairWarning)
            out = repair_covariance(P, where=where)
        if caught:
            self.repairs += 1
            warnings.warn(caught[0].message, CovarianceRepairWarning, stacklevel=3)
        return out

    def predict_batch(self, dt: float | None = None) -> np.ndarray:
        """Propagate mean and covariance; returns the cross-covariance of x_k and the prior x_k+1."""
        dt = self._dt if dt is None else dt
        self.P = self._repaired(self.P, " before prediction")
        sigmas = self.points_fn.sigma_points(self.x, self.P)
        self.sigmas_f = self.fx_batch(sigmas, dt)
        x0 = self.x.copy()
        self.x, self.P = unscented_transform(self.sigmas_f, self.Wm, self.Wc, self.Q,
                                             self.x_mean, self.residual_x)
        dx0 = self._resx(sigmas, x0[None, :])
        dx1 = self._resx(self.sigmas_f, self.x[None, :])
        C = (self.Wc[:, None] * dx0).T @ dx1
        self.x_prior, self.P_prior = self.x.copy(), self.P.copy()
        return C

    def update_batch(self, z: np.ndarray, R: np.ndarray, hx_batch, residual_z=None) -> None:
        """Measurement update with the sensors present: hx_batch(sigmas) -> (2n+1, m)."""
        residual_z = residual_z or np.subtract
        sigmas_h = np.atleast_2d(hx_batch(self.sigmas_f))
        zp, S = unscented_transform(sigmas_h, self.Wm, self.Wc, R, None, residual_z)
        S = self._repaired(S, " (innovation)")
        dx = self._resx(self.sigmas_f, self.x[None, :])
        dz = residual_z(sigmas_h, zp[None, :])
        Pxz = (self.Wc[:, None] * dx).T @ dz
        K = np.linalg.solve(S, Pxz.T).T
        self.y = residual_z(z, zp)
        self.x = self.x + K @ self.y
        self.P = self._repaired(self.P - K @ S @ K.T, " after update")
        self.S, self.K = S, K
        self.x_post, self.P_post = self.x.copy(), self.P.copy()

    @staticmethod
    def smooth(fp: ForwardPass, gains: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Unscented RTS smoother over a forward pass: smoothed means (N, n) and covariances.
        ``gains`` (N, n, n), if given, receives the smoother gains G_k (G_{N-1} = 0)."""
        N = fp.x.shape[0]
        xs, Ps = fp.x.copy(), fp.P.copy()
        for k in range(N - 2, -1, -1):
            Pp = repair_covariance(fp.P_prior[k + 1])
            G = np.linalg.solve(Pp, fp.C[k + 1].T).T
            if gains is not None:
                gains[k] = G
            xs[k] = fp.x[k] + G @ (xs[k + 1] - fp.x_prior[k + 1])
            Ps[k] = repair_covariance(fp.P[k] + G @ (Ps[k + 1] - Pp) @ G.T)
        return xs, Ps


@dataclass
class SmootherLinearisation:
    """The filter and smoother linearised about their trajectory, to carry perturbations.

    F[k] : (n, n) state transition k-1 -> k (Jacobian of the process model; F[0] unused)
    W[k] : (n, n) what the step-k measurement updates leave of the prior's error: e <- W e,
           W = prod (I - K H) over that step's updates (H the measurement Jacobian)
    G[k] : (n, n) smoother gain of step k
    """

    F: np.ndarray
    W: np.ndarray
    G: np.ndarray

    def response(self, exogenous: list[int], D: np.ndarray) -> np.ndarray:
        """The smoothed estimate's response to states the filter models as random walks, when the
        true system instead follows the histories ``D`` (N, len(exogenous), K) of perturbations:
        the smoother's transfer of those states, seen by its own linearised equations.

        Returns (N, n, K): the smoothed perturbation of every state.
        """
        N, n = self.F.shape[0], self.F.shape[1]
        K = D.shape[2]
        idx = np.asarray(exogenous)
        truth = np.zeros((n, K))
        est = np.zeros((n, K))
        prior = np.zeros((N, n, K))
        post = np.zeros((N, n, K))
        for k in range(N):
            if k:
                truth = self.F[k] @ truth
                est = self.F[k] @ est
            truth[idx] = D[k]
            prior[k] = est
            est = truth - self.W[k] @ (truth - est)
            post[k] = est
        out = post.copy()
        for k in range(N - 2, -1, -1):
            out[k] = post[k] + self.G[k] @ (out[k + 1] - prior[k + 1])
        return out

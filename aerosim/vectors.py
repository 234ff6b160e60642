"""Three-vector algebra along the last axis, for the per-sample loops of the filters and replays:
the cross product, its matrix, and the body-to-NED rotation of 3-2-1 Euler angles."""

from __future__ import annotations

import numpy as np


def cross(a, b) -> np.ndarray:
    """``np.cross(a, b)`` of 3-vectors along the last axis (broadcast), without its per-call
    overhead (axis moves and checks cost more than the products for the (N, 3) arrays a filter's
    sigma points are): the same products in the same order, so the same bits."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def skew(r) -> np.ndarray:
    """The matrix S with S @ b = r x b; for rows of vectors B, ``B @ S.T`` is ``cross(r, B)``."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def dcm_body_to_ned(phi, th, psi) -> np.ndarray:
    """(..., 3, 3) rotation body -> NED for arrays of Euler angles (3-2-1)."""
    return dcm_from_trig(np.sin(phi), np.cos(phi), np.sin(th), np.cos(th), np.sin(psi), np.cos(psi))


def dcm_from_trig(sphi, cphi, sth, cth, sps, cps) -> np.ndarray:
    """:func:`dcm_body_to_ned` from the angles' sines and cosines, for a loop that has them."""
    C = np.empty(np.shape(sphi) + (3, 3))
    sth_cps, sth_sps = sth * cps, sth * sps
    C[..., 0, 0], C[..., 0, 1], C[..., 0, 2] = cth * cps, sphi * sth_cps - cphi * sps, cphi * sth_cps + sphi * sps
    C[..., 1, 0], C[..., 1, 1], C[..., 1, 2] = cth * sps, sphi * sth_sps + cphi * cps, cphi * sth_sps - sphi * cps
    C[..., 2, 0], C[..., 2, 1], C[..., 2, 2] = -sth, sphi * cth, cphi * cth
    return C

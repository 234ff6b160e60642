"""Three-vector algebra along the last axis, for the per-sample loops of the filters and replays."""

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

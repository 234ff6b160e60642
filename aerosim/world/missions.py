"""Mission profiles of the synthetic flights: DTFT1 (the paper's flight) and a DTFT2-like one.

DTFT1 (February 2007, ../shared/notes/ftb1.md): release from a stratospheric balloon at 20.2 km,
pitch-over into an accelerating dive, alpha held near 7 deg while the vehicle pulls out, Mach 0.57
at t = 17 s and a peak near Mach 1.08 at 10-15 km, wings level and beta near zero, and at t = 39 s
the safety mode, which drives the surfaces rapidly to neutral and excites the short period. The
synthetic flight lasts 60 s.

DTFT2-like (April 2010): release at 24 km, Mach up to about 1.2, a longer pull-up, a constant-speed
alpha sweep, two turns with sideslip, a final pull-up slowing to low Mach. A second flight the
identification never sees, for validation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable


from .fcs import Commands

D = math.radians


def _ramp(t: float, t0: float, t1: float, a: float, b: float) -> float:
    if t <= t0:
        return a
    if t >= t1:
        return b
    x = (t - t0) / (t1 - t0)
    return a + (b - a) * x * x * (3.0 - 2.0 * x)  # smoothstep


@dataclass(frozen=True)
class Mission:
    """A profile: initial state, duration, and the FCS commands as a function of time."""

    name: str
    description: str
    initial: dict[str, float]
    duration_s: float
    commands: Callable[[float], Commands]
    events: dict[str, float]


def _dtft1(t: float) -> Commands:
    if t >= 39.0:
        return Commands(0.0, engaged=False)            # safety mode: surfaces to neutral
    alpha = _ramp(t, 8.0, 16.0, D(0.0), D(7.0))         # pitch-over dive, then alpha 7 deg
    return Commands(alpha)


def _dtft2(t: float) -> Commands:
    alpha = _ramp(t, 6.0, 14.0, D(0.0), D(7.5))                     # dive, then long pull-up
    if 55.0 <= t < 75.0:                                             # alpha sweep 3.5 -> 11.5 deg
        alpha = D(7.5) + D(4.0) * math.sin(2 * math.pi * (t - 55.0) / 20.0)
    phi = 0.0
    beta = 0.0
    for t0, sign in ((80.0, 1.0), (100.0, -1.0)):                    # two turns with sideslip
        phi += sign * (_ramp(t, t0, t0 + 3.0, 0.0, D(30.0)) - _ramp(t, t0 + 9.0, t0 + 12.0, 0.0, D(30.0)))
        beta += sign * (_ramp(t, t0 + 2.0, t0 + 4.0, 0.0, D(2.0)) - _ramp(t, t0 + 6.0, t0 + 8.0, 0.0, D(2.0)))
    if t >= 75.0:
        alpha = _ramp(t, 75.0, 78.0, alpha, D(6.0))
    if t >= 118.0:
        alpha = _ramp(t, 118.0, 125.0, D(6.0), D(11.0))              # final pull-up, slowing down
    return Commands(alpha, phi, beta)


MISSIONS: dict[str, Mission] = {
    "dtft1": Mission(
        "dtft1", "DTFT1: 20.2 km release, dive to Mach ~1.08 with alpha 7 deg, safety mode at 39 s",
        {"h_m": 20200.0, "tas_m_s": 5.0, "alpha_rad": 0.0, "beta_rad": 0.0, "phi_rad": 0.0,
         "theta_rad": D(-85.0), "psi_rad": 0.0, "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0},
        60.0, _dtft1, {"safety_mode_s": 39.0}),
    "dtft2": Mission(
        "dtft2", "DTFT2-like: 24 km release, Mach ~1.2, alpha sweep, two turns with sideslip, final pull-up",
        {"h_m": 24000.0, "tas_m_s": 25.0, "alpha_rad": 0.0, "beta_rad": 0.0, "phi_rad": 0.0,
         "theta_rad": D(-70.0), "psi_rad": 0.0, "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0},
        140.0, _dtft2, {"alpha_sweep_s": 55.0, "turn1_s": 80.0, "turn2_s": 100.0, "pull_up_s": 118.0}),
}


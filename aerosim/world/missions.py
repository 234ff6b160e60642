"""Mission profiles of the synthetic flights: DTFT1 (the paper's flight) and a DTFT2-like one.

DTFT1 (February 2007, ../shared/notes/ftb1.md): release from a stratospheric balloon at 20.2 km,
pitch-over into an accelerating dive, alpha held near 7 deg while the vehicle pulls out, Mach 0.57
at t = 17 s and a peak near Mach 1.08 at 10-15 km, wings level and beta near zero, and at t = 39 s
the safety mode, which drives the surfaces rapidly to neutral and excites the short period. The
synthetic flight lasts 60 s.

DTFT2-like (April 2010): release at 24 km, Mach up to about 1.2, a longer pull-up, a constant-speed
alpha sweep, two turns with sideslip, a final pull-up slowing to low Mach. A second flight the
identification never sees, for validation. With the ``flow_separation`` effect on, its alpha sweep
reaches 13.5 deg instead of 11.5 deg, past the separation break point (:func:`mission_for`).

Multistep (a powered aircraft's classic identification manoeuvre, :func:`multistep_mission`): trimmed
level flight at 55 m/s and 1500 m, then open loop (no FCS, as a pilot flies it): an elevator
3-2-1-1, an aileron doublet, a rudder doublet, a thrust step and an elevator doublet, 60 s in all.
It needs a vehicle with a thrust line; the trim is the true vehicle's (what the pilot trims to).
Longitudinal: the same without the lateral inputs (3-2-1-1, thrust step at 16 s, elevator doublet at
28 s, 40 s in all), the kind of record a longitudinal flight test writes.

Stall (quasi-steady): release at 20 km, a dive to gain speed, then alpha ramped slowly (0.45 deg/s)
from 5 deg to 16 deg, held, and ramped back down to 5 deg, wings level: the manoeuvre that shows
stall hysteresis, C_L and C_m against alpha differing while alpha rises and while it falls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from ..errors import AerosimError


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
    thrust_n: Callable[[float], float] | None = None   # a powered vehicle's thrust history [N]


def _dtft1(t: float) -> Commands:
    if t >= 39.0:
        return Commands(0.0, engaged=False)            # safety mode: surfaces to neutral
    alpha = _ramp(t, 8.0, 16.0, D(0.0), D(7.0))         # pitch-over dive, then alpha 7 deg
    return Commands(alpha)


def _dtft2(t: float, sweep_deg: float = 4.0) -> Commands:
    alpha = _ramp(t, 6.0, 14.0, D(0.0), D(7.5))                     # dive, then long pull-up
    if 55.0 <= t < 75.0:                                             # alpha sweep 3.5 -> 11.5 deg
        alpha = D(7.5) + D(sweep_deg) * math.sin(2 * math.pi * (t - 55.0) / 20.0)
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


def _dtft2_deep(t: float) -> Commands:
    return _dtft2(t, sweep_deg=6.0)


def _stall(t: float) -> Commands:
    alpha = _ramp(t, 6.0, 14.0, D(0.0), D(5.0))                      # pitch over, then alpha 5 deg
    if t > 22.0:
        up = min((t - 22.0) / 24.4, 1.0)                             # 5 -> 16 deg at 0.45 deg/s
        alpha = D(5.0 + 11.0 * up)
    if t > 49.0:
        down = min((t - 49.0) / 24.4, 1.0)                           # and back to 5 deg
        alpha = D(16.0 - 11.0 * down)
    return Commands(alpha)


def _pulse(t: float, t0: float, steps: tuple[tuple[float, float], ...]) -> float:
    """A multistep input from ``t0``: (duration [s], level) pieces, 0 outside."""
    for length, level in steps:
        if t0 <= t < t0 + length:
            return level
        t0 += length
    return 0.0


def multistep_mission(vehicle, model, tas_m_s: float = 55.0, h_m: float = 1500.0,
                      lateral: bool = True) -> Mission:
    """The open-loop multistep manoeuvre about level-flight trim (see the module docstring).

    ``lateral=False`` is the longitudinal record of a business jet's test (scenario
    ``longitudinal``): the elevator 3-2-1-1, the thrust step and the elevator pulse, no lateral input.
    """
    from ..trim import trim_level_flight

    if vehicle.thrust is None:
        raise AerosimError(f"{vehicle.source or vehicle.name}: the multistep scenario flies a powered "
                           "vehicle (vehicle.toml [propulsion]); choose dtft1, dtft2 or stall")
    alpha, de0, thrust = trim_level_flight(model, vehicle, tas_m_s, h_m)
    e, a, r = D(2.0), D(5.0), D(4.0)
    u = 0.45                                                       # 3-2-1-1 time unit [s]
    t_thrust, t_pulse, duration = (36.0, 48.0, 60.0) if lateral else (16.0, 28.0, 40.0)

    # each additional input moves on its own at 9.5-12.5 s: a deflection a 3-deg doublet, a gear or
    # speed brake (a fraction of travel) out and back in
    extra = tuple(vehicle.inputs)
    moves = {name: ((1.5, D(3.0)), (1.5, -D(3.0))) if vehicle.surface(name).position == "angle" else ((3.0, 1.0),)
             for name in extra}

    def commands(t: float) -> Commands:
        de = de0 + _pulse(t, 4.0, ((3 * u, e), (2 * u, -e), (u, e), (u, -e)))
        de += _pulse(t, t_pulse, ((1.0, -e), (1.0, e)))
        da = _pulse(t, 14.0, ((1.5, a), (1.5, -a))) if lateral else 0.0
        dr = _pulse(t, 26.0, ((1.5, r), (1.5, -r))) if lateral else 0.0
        inputs = tuple((name, _pulse(t, 9.5, moves[name])) for name in extra)
        return Commands(alpha, direct=(de, da, dr), inputs=inputs)

    def thrust_n(t: float) -> float:
        return thrust * (1.0 + _pulse(t, t_thrust, ((6.0, 0.25),)))

    initial = {"h_m": h_m, "tas_m_s": tas_m_s, "alpha_rad": alpha, "beta_rad": 0.0, "phi_rad": 0.0,
               "theta_rad": alpha, "psi_rad": 0.0, "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0}
    events = {"elevator_3211_s": 4.0, "thrust_step_s": t_thrust, "elevator_doublet_s": t_pulse}
    events |= {f"{name}_input_s": 9.5 for name in extra}
    if lateral:
        events |= {"aileron_doublet_s": 14.0, "rudder_doublet_s": 26.0}
        what = "elevator 3-2-1-1, aileron and rudder doublets, thrust step +25 %, elevator doublet"
    else:
        what = "elevator 3-2-1-1, thrust step +25 %, elevator doublet; no lateral input"
    return Mission("multistep" if lateral else "longitudinal",
                   f"multistep about level trim at {tas_m_s:g} m/s, {h_m:g} m: {what}", initial, duration, commands,
                   events, thrust_n)


def mission_for(scenario: str, effects, vehicle=None, model=None) -> Mission:
    """The mission of ``scenario`` for a truth with ``effects`` (DTFT2's sweep deepens with flow separation);
    ``multistep`` is built for ``vehicle`` about the level-flight trim of ``model``."""
    if scenario in ("multistep", "longitudinal"):
        return multistep_mission(vehicle, model, lateral=scenario == "multistep")
    m = MISSIONS[scenario]
    if scenario == "dtft2" and "flow_separation" in effects:
        return Mission(m.name, m.description + "; alpha sweep to 13.5 deg", m.initial, m.duration_s, _dtft2_deep,
                       m.events)
    return m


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
    "stall": Mission(
        "stall", "quasi-steady stall: 20 km release, dive, alpha ramped 5 -> 16 -> 5 deg at 0.45 deg/s",
        {"h_m": 20000.0, "tas_m_s": 5.0, "alpha_rad": 0.0, "beta_rad": 0.0, "phi_rad": 0.0,
         "theta_rad": D(-85.0), "psi_rad": 0.0, "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0},
        80.0, _stall, {"ramp_up_s": 22.0, "alpha_max_s": 46.4, "ramp_down_s": 49.0, "alpha_min_s": 73.4}),
}


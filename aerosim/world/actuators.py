"""Surface actuators of the truth vehicle: second order, rate and position limited, with delay.

The flight-control commands reach the surfaces through this model in Python, and JSBSim is then
given the surface positions (its own first-order actuators are switched off), so that the truth
can be richer than the first-order lag of vehicle.toml an identification would assume:

    x'' = w^2 (u(t - T) - x) - 2 zeta w x',  |x'| <= rate limit,  min <= x <= max

integrated with semi-implicit Euler at the simulation step. With ``zeta = 1`` and
``w = 2 / tau`` it is close to the nominal first-order lag of time constant ``tau``.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from ..vehicle import Surface


@dataclass
class ActuatorModel:
    """Dynamics of one actuator. ``delay_s`` is a transport delay of the command."""

    omega_rad_s: float
    zeta: float
    rate_limit_rad_s: float
    min_rad: float
    max_rad: float
    delay_s: float = 0.0

    @classmethod
    def nominal(cls, surface: Surface) -> "ActuatorModel":
        """The vehicle.toml actuator: critically damped, bandwidth matching its time constant."""
        w = 2.0 / surface.tau_s if surface.tau_s > 0 else 200.0
        return cls(w, 1.0, surface.rate_limit_rad_s, surface.min_rad, surface.max_rad)


class Actuator:
    """State of one actuator, advanced one simulation step at a time."""

    def __init__(self, model: ActuatorModel, dt: float, initial_rad: float = 0.0):
        self.m, self.dt = model, dt
        self.x = float(initial_rad)
        self.v = 0.0
        n = int(round(model.delay_s / dt))
        self._queue = deque([float(initial_rad)] * n) if n > 0 else None

    def step(self, command_rad: float) -> float:
        m = self.m
        u = float(np.clip(command_rad, m.min_rad, m.max_rad))
        if self._queue is not None:
            self._queue.append(u)
            u = self._queue.popleft()
        a = m.omega_rad_s ** 2 * (u - self.x) - 2.0 * m.zeta * m.omega_rad_s * self.v
        self.v = float(np.clip(self.v + a * self.dt, -m.rate_limit_rad_s, m.rate_limit_rad_s))
        x = self.x + self.v * self.dt
        if x > m.max_rad or x < m.min_rad:
            x = float(np.clip(x, m.min_rad, m.max_rad))
            self.v = 0.0
        self.x = x
        return x

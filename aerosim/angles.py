"""Angle channels that wrap: unwrapping and the repair of a recorder's smeared wrap.

A recorder writes a heading in [0, 360) or (-180, 180]; each time it crosses north the value jumps
by a turn. When the recorder filters the channel before it samples it (most do), the jump is
smeared over a few samples that lie anywhere in between (359, 241, 118, 2 deg): a plain unwrap
keeps those as a real, impossibly fast turn, and a compatibility check then explains it with a
150 m/s wind. :func:`repair_wraps` finds every run of steps faster than ``max_step_rad``, checks
that it starts and ends a whole number of turns apart (0 for a spike), removes the turns and
replaces the smeared samples by a straight line; what it repaired is returned per time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import AerosimError

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class WrapRepair:
    """One repaired place: the time it starts, the rows it spans, the whole turns removed."""

    channel: str
    time_s: float
    first_row: int        # file row of the first replaced sample (1 = header)
    samples: int          # samples replaced by the straight line (0: a clean wrap)
    turns: int            # whole turns added to every later sample (+1: the recorder had dropped by 360 deg)

    def as_dict(self) -> dict:
        return {"channel": self.channel, "time_s": self.time_s, "first_row": self.first_row,
                "samples": self.samples, "turns": self.turns}


#: Near a vertical attitude heading and bank are singular (psi' and phi' grow as 1/cos(theta)) and
#: flip by 180 deg as theta passes +-90 deg: their fast steps there are the kinematics, not a glitch.
VERTICAL_RAD = np.radians(80.0)


def repair_wraps(t: np.ndarray, x: np.ndarray, channel: str, where: str, max_step_rad: float = 0.5,
                 max_samples: int = 8, first_row: int = 2,
                 theta: np.ndarray | None = None) -> tuple[np.ndarray, list[WrapRepair]]:
    """``x`` [rad] unwrapped, with every smeared wrap or spike repaired.

    ``max_step_rad``: the largest change between two samples the vehicle can make (a wrap or
    glitch is faster); ``max_samples``: the longest smear repaired. A fast run that does not end a
    whole number of turns from where it started, or is longer, is refused with its rows named.
    ``first_row`` is the file row of sample 0 (for the messages). With the pitch angle ``theta``,
    steps within 10 deg of a vertical attitude (and 4 samples either side) are left as they are.
    """
    x = np.asarray(x, float).copy()
    fast = np.abs(np.diff(x)) > max_step_rad
    if theta is not None:
        steep = np.abs(np.asarray(theta, float)) > VERTICAL_RAD
        if steep.any():
            near = np.convolve(steep.astype(float), np.ones(9), mode="same") > 0
            fast &= ~(near[:-1] | near[1:])
    repairs: list[WrapRepair] = []
    if not fast.any():
        return x, repairs
    idx = np.flatnonzero(fast)
    # consecutive fast steps (and fast steps one slow step apart: a smear with a plateau) form one event
    events: list[tuple[int, int]] = []
    a = b = int(idx[0])
    for k in idx[1:]:
        if k <= b + 2:
            b = int(k)
        else:
            events.append((a, b))
            a = b = int(k)
    events.append((a, b))
    for a, b in events:
        i0, i1 = a, b + 1                      # last good sample before, first good sample after
        total = x[i1] - x[i0]
        turns = int(np.round(total / TWO_PI))
        rest = total - turns * TWO_PI
        n_mid = i1 - i0 - 1
        rows = f"rows {i0 + first_row}-{i1 + first_row}"
        if n_mid > max_samples:
            raise AerosimError(f"{where}: {channel} changes faster than {max_step_rad:g} rad per sample over "
                               f"{n_mid + 1} samples at {rows} (t = {t[i0]:.3f}-{t[i1]:.3f} s): longer than a "
                               f"recorder's wrap ({max_samples} samples); check the channel")
        if abs(rest) > max_step_rad * (n_mid + 1):
            raise AerosimError(f"{where}: {channel} jumps by {np.degrees(total):.1f} deg at {rows} "
                               f"(t = {t[i0]:.3f}-{t[i1]:.3f} s), not a whole number of turns: a wrap or a spike "
                               "would come back to within a few degrees of a turn; check the channel")
        x[i1:] -= turns * TWO_PI
        if n_mid:
            x[i0 + 1:i1] = np.interp(t[i0 + 1:i1], [t[i0], t[i1]], [x[i0], x[i1]])
        repairs.append(WrapRepair(channel, float(t[i0 + 1]), i0 + 1 + first_row, n_mid, -turns))
    return x, repairs

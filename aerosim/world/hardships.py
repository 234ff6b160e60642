"""What makes a real flight-test record hard, on request per flight: the test's conditions, not the vehicle's.

An effect (:mod:`.effects`) is physics the truth has and a model may lack; a hardship is a
condition of the test or of its record that a tool must live with, and that leaves the truth as it
is. Each is asked for by name like an effect (``fly(..., hardships=["no_gps", "late_start=20"])``,
``aerosim world fly --hardship``), and acts in one place:

* ``no_gps`` — the record has no GPS channels (altitude, ground velocity, position): the
  reconstruction has the air data and the IMU alone;
* ``heading_wrap`` — released heading north-west of north, the vehicle crosses north, and the
  recorded heading (in [0, 360) deg, as a navigation solution gives it) jumps by 360 deg;
* ``late_start`` — the recorder starts late (the release is t = 0): the record begins in the middle
  of the flight, with no quiet start from which to know the initial state;
* ``trim_change`` — the flight-control system moves to a new trim mid-record (the commanded angle of
  attack steps by ``dalpha_deg``);
* ``speed_drift`` — the commanded angle of attack drifts slowly from ``start_s`` on, so the speed
  changes slowly, beyond the mission's own profile;
* ``lateral_free`` — the lateral loops are opened at ``time_s`` (ailerons and rudder held where they
  were) and a light side gust sets the lateral motion going: small lateral oscillations with no
  lateral input at all (at DTFT1's 20 km the suite's light turbulence is too weak to do it).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable

import numpy as np
import pandas as pd

from ..errors import AerosimError
from .effects import Effect, EffectSet, _p
from .fcs import Commands

HARDSHIPS: dict[str, Effect] = {h.name: h for h in (
    Effect("no_gps", "hardship", "", {},
           "the record has no GPS channels (h_gps_m, lat_rad, lon_rad, vn/ve/vd_m_s)"),
    Effect("heading_wrap", "hardship", "heading_deg", {
        "heading_deg": _p(359.7, "deg", "heading at release, just west of north")},
        "the flight crosses north and the recorded heading, in [0, 360) deg, jumps by 360 deg"),
    Effect("late_start", "hardship", "start_s", {
        "start_s": _p(17.0, "s", "time the recorder starts (the release is t = 0)")},
        "unknown initial state: the record begins in the middle of the flight"),
    Effect("trim_change", "hardship", "dalpha_deg", {
        "dalpha_deg": _p(1.5, "deg", "change of the commanded angle of attack"),
        "time_s": _p(31.0, "s", "start of the change"),
        "ramp_s": _p(1.5, "s", "duration of the change")},
        "the flight-control system moves to a new trim mid-record"),
    Effect("speed_drift", "hardship", "rate_deg_s", {
        "rate_deg_s": _p(0.06, "deg/s", "drift of the commanded angle of attack"),
        "start_s": _p(17.0, "s", "start of the drift")},
        "slow speed changes: the commanded angle of attack drifts, so the speed changes slowly"),
    Effect("lateral_free", "hardship", "time_s", {
        "time_s": _p(17.0, "s", "time the lateral loops are opened (ailerons and rudder held)"),
        "kick_m_s": _p(1.0, "m/s", "peak of the 1-s 1-cosine side gust (from the east) that sets the lateral "
                       "motion going then")},
        "small lateral oscillations with no lateral input: the lateral loops opened, the surfaces held, the "
        "motion set going by a side gust"),
)}

#: The GPS channels a record without GPS lacks.
GPS_CHANNELS = ("h_gps_m", "lat_rad", "lon_rad", "vn_m_s", "ve_m_s", "vd_m_s")


class HardshipSet(EffectSet):
    """Hardships of one flight, with resolved parameters, and where each acts."""

    registry = HARDSHIPS
    what = "hardship"

    def initial(self, initial: dict[str, float]) -> dict[str, float]:
        """The mission's release state (``heading_wrap``: its heading)."""
        if (h := self.get("heading_wrap")) is not None:
            return {**initial, "psi_rad": math.radians(h["heading_deg"])}
        return initial

    def commands(self, commands: Callable[[float], Commands]) -> Callable[[float], Commands]:
        """The mission's commands with the trim change and the drift of the commanded alpha (while
        the loops are engaged)."""
        trim, drift = self.get("trim_change"), self.get("speed_drift")
        if trim is None and drift is None:
            return commands

        def changed(t: float) -> Commands:
            cmd = commands(t)
            if not cmd.engaged or cmd.direct is not None:
                return cmd
            da = 0.0
            if trim is not None and t > trim["time_s"]:
                x = min((t - trim["time_s"]) / max(trim["ramp_s"], 1e-9), 1.0)
                da += trim["dalpha_deg"] * x * x * (3.0 - 2.0 * x)
            if drift is not None and t > drift["start_s"]:
                da += drift["rate_deg_s"] * (t - drift["start_s"])
            return dataclasses.replace(cmd, alpha_rad=cmd.alpha_rad + math.radians(da))

        return changed

    def lateral_hold_from(self) -> float | None:
        """When the lateral loops open (``lateral_free``), or None."""
        h = self.get("lateral_free")
        return None if h is None else h["time_s"]

    def side_gust(self, t: float) -> float:
        """The east gust that sets the free lateral motion going [m/s] (``lateral_free``; else 0)."""
        h = self.get("lateral_free")
        if h is None or not 0.0 <= t - h["time_s"] <= 1.0:
            return 0.0
        return 0.5 * h["kick_m_s"] * (1.0 - math.cos(2.0 * math.pi * (t - h["time_s"])))

    def record(self, frame: pd.DataFrame) -> pd.DataFrame:
        """The measured record as the hardships leave it (the heading in [0, 2 pi); no GPS channels;
        starting late)."""
        if "heading_wrap" in self and "psi_rad" in frame.columns:   # (the sensor noise is added to [0, 2 pi))
            frame = frame.assign(psi_rad=np.mod(frame["psi_rad"].to_numpy(), 2.0 * np.pi))
        if "no_gps" in self:
            frame = frame.drop(columns=[c for c in GPS_CHANNELS if c in frame.columns])
        if (h := self.get("late_start")) is not None:
            t = frame["time_s"].to_numpy()
            if h["start_s"] >= t[-1] - 1.0:
                raise AerosimError(f"hardship late_start: start_s = {h['start_s']:g} s leaves less than 1 s of the "
                                   f"record ({t[0]:g} to {t[-1]:g} s)")
            frame = frame[frame["time_s"] >= h["start_s"] - 1e-9].reset_index(drop=True)
        return frame

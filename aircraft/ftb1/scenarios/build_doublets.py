"""Build the shipped open-loop scenario: elevon and rudder doublets from a pitch-trimmed glide.

Writes ``doublets.csv`` (surface positions: ``time_s, elevon_left_rad, elevon_right_rad,
rudder_rad``, 100 Hz, 20 s) and ``doublets_ic.toml`` (the initial state, canonical channel
names). The start is a DTFT1-like subsonic dive (15 km, Mach 0.8, alpha 5 deg, theta -15 deg),
trimmed in pitch with the preflight parameter set (aerosim.trim); then, on top of the trim
elevator: a 1 deg symmetric-elevon doublet at 2 s (1 s per half), a 0.5 deg differential-elevon
(aileron) doublet at 7 s and a 1 deg rudder doublet at 12 s (0.5 s per half). Small on purpose: the
assumed FTB1 is statically unstable in pitch subsonic (as the paper says) and rolls hard. Run
``python aircraft/ftb1/scenarios/build_doublets.py``; a test checks the shipped files match.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
IC = {"h_m": 15000.0, "mach": 0.8, "alpha_rad": float(np.radians(5.0)), "beta_rad": 0.0,
      "phi_rad": 0.0, "theta_rad": float(np.radians(-15.0)), "psi_rad": 0.0,
      "p_rad_s": 0.0, "q_rad_s": 0.0, "r_rad_s": 0.0}
DURATION_S = 20.0
RATE_HZ = 100.0


def doublet(t: np.ndarray, start: float, half: float, amplitude: float) -> np.ndarray:
    """+amplitude for `half` seconds from `start`, then -amplitude for `half` seconds."""
    return amplitude * (((t >= start) & (t < start + half)).astype(float)
                        - ((t >= start + half) & (t < start + 2 * half)).astype(float))


def build() -> tuple[str, str]:
    from aerosim.aero import StructuredAeroModel
    from aerosim.params import ParameterSet
    from aerosim.trim import trim_elevator
    from aerosim.vehicle import Vehicle

    vehicle = Vehicle.load(HERE.parent / "vehicle.toml")
    model = StructuredAeroModel(ParameterSet.load(HERE.parent / "params" / "preflight.json"))
    de_trim = trim_elevator(model, vehicle, IC["mach"], IC["alpha_rad"])
    t = np.round(np.arange(int(DURATION_S * RATE_HZ) + 1) / RATE_HZ, 9)
    de = de_trim + doublet(t, 2.0, 1.0, np.radians(1.0))
    da = doublet(t, 7.0, 0.5, np.radians(0.5))
    dr = doublet(t, 12.0, 0.5, np.radians(1.0))
    # mixing of vehicle.toml: de = (L + R)/2, da = (R - L)/2
    frame = pd.DataFrame({"time_s": t, "elevon_left_rad": de - da, "elevon_right_rad": de + da,
                          "rudder_rad": dr})
    csv = frame.to_csv(index=False, float_format="%.12g", lineterminator="\n")
    ic = ["# Initial state of doublets.csv (written by build_doublets.py; canonical channels, SI)",
          f"# pitch trim elevator at this state: {np.degrees(de_trim):.6f} deg"]
    ic += [f"{k} = {v!r}" for k, v in IC.items()]
    return csv, "\n".join(ic) + "\n"


def main() -> int:
    from aerosim.fileio import atomic_write_text

    csv, ic = build()
    atomic_write_text(HERE / "doublets.csv", csv)
    atomic_write_text(HERE / "doublets_ic.toml", ic)
    print(f"wrote {HERE / 'doublets.csv'} and {HERE / 'doublets_ic.toml'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

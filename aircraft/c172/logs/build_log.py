"""Build aircraft/c172/logs/flight_log.csv: a synthetic multistep flight as a data system writes it.

The flight comes from aerosim's synthetic world (``aerosim.world``: the c172 truth, the multistep
manoeuvre, seed 3, with the ``air_data`` effect: vane biases, an upwash scale factor and a 60 ms
delay for the compatibility check to find). It is then written the way a flight-test recorder
would: its own column names, time in milliseconds, angles in degrees, rates in deg/s,
accelerations in g (normal load factor positive up), pressure altitude in feet, airspeed in knots,
static pressure in hPa, thrust in lbf, at 4-6 significant digits. ``channel_map.toml`` maps it back.

Run ``python aircraft/c172/logs/build_log.py`` to rewrite it (a test checks the shipped file matches).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))  # run from a checkout without installing

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from aerosim.fileio import atomic_write_text  # noqa: E402
from aerosim.world import fly  # noqa: E402

G0, FT, KT, LBF = 9.80665, 0.3048, 0.514444, 4.4482216152605
DEG = np.degrees(1.0)


def build() -> pd.DataFrame:
    m = fly("multistep", effects=["air_data"], seed=3, aircraft_dir=HERE.parent).measured.frame
    cols = {
        "t_ms": np.round(m["time_s"] * 1000.0).astype(int),
        "AOA": m["alpha_rad"] * DEG, "AOS": m["beta_rad"] * DEG,
        "P": m["p_rad_s"] * DEG, "Q": m["q_rad_s"] * DEG, "R": m["r_rad_s"] * DEG,
        "NX": m["ax_m_s2"] / G0, "NY": m["ay_m_s2"] / G0, "NZ": -m["az_m_s2"] / G0,
        "PHI": m["phi_rad"] * DEG, "THETA": m["theta_rad"] * DEG, "PSI": m["psi_rad"] * DEG,
        "HP": m["h_m"] / FT, "KTAS": m["tas_m_s"] / KT, "MACH": m["mach"],
        "PS": m["qbar_pa"] / (0.7 * m["mach"] ** 2) / 100.0,      # static pressure from qbar = 0.7 p M^2
        "LAT": m["lat_rad"] * DEG, "LON": m["lon_rad"] * DEG, "HGPS": m["h_gps_m"] / FT,
        "VN": m["vn_m_s"], "VE": m["ve_m_s"], "VD": m["vd_m_s"],
        "DE": m["elevator_rad"] * DEG, "DAL": m["aileron_left_rad"] * DEG, "DAR": m["aileron_right_rad"] * DEG,
        "DR": m["rudder_rad"] * DEG, "THRUST": m["thrust_n"] / LBF,
    }
    return pd.DataFrame(cols)


if __name__ == "__main__":
    frame = build()
    path = atomic_write_text(HERE / "flight_log.csv", frame.to_csv(index=False, float_format="%.7g"))
    print(f"wrote {path} ({len(frame)} rows)")

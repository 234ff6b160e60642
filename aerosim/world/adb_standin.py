"""The preflight aerodynamic database stand-in, from independent engineering aerodynamics.

CIRA's preflight database of FTB1 is not public. This module makes a stand-in on a grid like the
paper's Sec. V.A, **without the structured model** (a database made by the model would make the
preflight fit exact by construction). The aerodynamics are classical engineering estimates:

* compressibility of every derivative: Prandtl-Glauert 1/sqrt(1 - M^2) subsonic and Ackeret
  1/sqrt(M^2 - 1) supersonic, each kept finite near M = 1 by a transonic "thickness" delta
  (1/sqrt(|1 - M^2| + delta^2)), blended through M = 1 with a logistic weight of width 0.035;
* lift: attached-flow normal force C_N_alpha sin(a) cos(a) plus Polhamus vortex lift
  K_v sin^2(a) cos(a) (K_v ~ 1/3 subsonic, decaying supersonic);
* drag: zero-lift drag with a drag-divergence rise (Korn-like, peaking at Mach 1.03) and an
  Ackeret wave-drag decay beyond, plus the drag due to normal force C_N sin(a);
* pitching moment about the moment reference point: the normal force times the distance from
  the centre of pressure, which moves aft through the transonic range (slightly unstable subsonic,
  strongly stable supersonic, as Sec. V.A reports), a zero-alpha moment, pitch damping;
* lateral-directional: slender-body trends for C_Y_beta, C_l_beta (growing with alpha), C_n_beta,
  roll and yaw damping, and control effectiveness of elevons and rudders falling as 1/sqrt(M^2-1)
  supersonic, with a mild loss at large deflection (sin-like) and at high alpha.

Reference numbers were tuned to the paper's Sec. V.A curves and the preflight column of Table 1
(../shared/notes/ftb1.md). The 1-sigma uncertainty model is the usual one of a preflight
database: per coefficient ``sigma = a + r |C|``, per main derivative a fraction of its value, both
raised through the transonic range where wind-tunnel and CFD data are weakest.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..adb import COLUMNS, AeroDatabase, grid_rows
from ..vehicle import Vehicle

D = math.radians

MACH = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.925, 0.95, 0.975, 1.0, 1.025, 1.05, 1.075, 1.1,
        1.15, 1.2, 1.3]
ALPHA_DEG = [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]


def _sweeps() -> dict[str, dict[str, list[float]]]:
    m = MACH
    a = [D(x) for x in ALPHA_DEG]
    return {
        "static": {"mach": m, "alpha_rad": a},
        "beta": {"mach": m, "alpha_rad": a, "beta_rad": [D(2.0), D(4.0), D(6.0)]},
        "pitch_rate": {"mach": m, "alpha_rad": a, "q_hat": [0.01, 0.02]},
        "roll_rate": {"mach": m, "alpha_rad": a, "p_hat": [0.01, 0.02]},
        "yaw_rate": {"mach": m, "alpha_rad": a, "r_hat": [0.01, 0.02]},
        "elevator": {"mach": m, "alpha_rad": a, "de_rad": [D(x) for x in (-20, -15, -10, -5, 5, 10, 15)]},
        "aileron": {"mach": m, "alpha_rad": a, "da_rad": [D(x) for x in (-10, -5, 5, 10)]},
        "rudder": {"mach": m, "alpha_rad": a, "dr_rad": [D(x) for x in (-15, -10, -5, 5, 10, 15)]},
    }


# --------------------------------------------------------------------------- compressibility
def _w_sup(M):
    """Logistic weight of the supersonic branch, 0 subsonic, 1 supersonic."""
    return 1.0 / (1.0 + np.exp(-(M - 1.0) / 0.035))


def _compress(M, delta_sub: float, sup_scale: float, delta_sup: float):
    """Prandtl-Glauert subsonic, Ackeret supersonic, normalised to 1 at M = 0, blended at M = 1."""
    pg = np.sqrt(1.0 + delta_sub ** 2) / np.sqrt(np.abs(1.0 - M ** 2) + delta_sub ** 2)
    ack = sup_scale / np.sqrt(np.abs(M ** 2 - 1.0) + delta_sup ** 2)
    w = _w_sup(M)
    return (1.0 - w) * pg + w * ack


def _gauss(M, centre, width):
    return np.exp(-(((M - centre) / width) ** 2))


# --------------------------------------------------------------------------- the aerodynamics
def engineering_coefficients(M, alpha, beta, p_hat, q_hat, r_hat, de, da, dr) -> dict[str, np.ndarray]:
    """(C_D, C_S, C_L, C_l, C_m, C_n) of the engineering model, wind axes / body axes about the MRP."""
    M, alpha, beta = (np.asarray(x, float) for x in (M, alpha, beta))
    sa, ca, sb, cb = np.sin(alpha), np.cos(alpha), np.sin(beta), np.cos(beta)
    w = _w_sup(M)
    k_lift = _compress(M, 0.72, 1.23, 1.11)          # lift slope: 4.6/rad at M 0.3, peak ~6.9 near 0.9
    k_ctrl = _compress(M, 1.61, 0.80, 0.96)          # control surfaces
    k_lat = _compress(M, 1.88, 0.51, 0.80)           # lateral static derivatives
    k_damp = 1.0 - 0.35 * w                          # damping derivatives drop supersonic

    # lift (normal force + Polhamus vortex lift)
    cn_alpha = 4.55 * k_lift
    k_v = 0.34 * (1.0 - 0.4 * w)
    cl0 = 0.04 * (1.0 - w) - 0.16 * w * (1.0 - 0.2 * np.tanh((M - 1.1) / 0.2))
    de_eff = np.sin(1.3 * de) / 1.3                  # effectiveness loss at large deflection
    CL = (cl0 * ca ** 2 + cn_alpha * sa * ca * cb ** 2 + k_v * sa ** 2 * np.abs(ca) - 0.09 * sb ** 2
          + (2.4 * k_damp) * q_hat + 1.60 * k_ctrl * de_eff * (1.0 - 0.3 * np.abs(alpha)) * ca
          - 0.18 * da ** 2)

    # drag: zero-lift (with drag divergence), normal-force tilt, sideslip and controls
    cd0 = (0.058 + 0.012 * M ** 2 / (1.0 + M ** 2) + 0.047 * _gauss(M, 1.03, 0.09) * (1.0 - 0.4 * w)
           + 0.032 * w / np.sqrt(np.abs(M ** 2 - 1.0) + 0.5))
    CN = cn_alpha * sa * ca + k_v * sa ** 2
    CD = (cd0 + CN * sa * 0.95 - 0.045 * w * sa * ca + 0.47 * sb ** 2 + 0.02 * np.abs(de) + 0.38 * de ** 2
          + 0.27 * da ** 2 + 0.19 * dr ** 2)

    # pitching moment about the MRP: centre of pressure moving aft through transonic
    x_cp = -0.0113 + 0.063 / (1.0 + np.exp(-(M - 1.03) / 0.08))   # (x_cp - x_mrp)/L, aft positive
    cm0 = -0.020 - 0.040 * w * (1.0 - 0.15 * np.exp(-(M - 1.0) / 0.3))
    CM = (cm0 * ca ** 2 - x_cp * CN - 0.095 * sa ** 2 - (3.9 * k_damp) * q_hat
          - 1.255 * k_ctrl * de_eff * ca + 0.28 * de * alpha + 0.05 * da ** 2)

    # lateral-directional
    cy_beta = 0.84 * k_lat
    CS = (cy_beta * sb * cb * ca + 0.28 * sa * sb - 0.47 * r_hat * ca + 0.05 * p_hat + 0.09 * sa * p_hat
          - 0.26 * k_ctrl * np.sin(dr) + 0.018 * da)
    cl_beta = -(0.041 * k_lat + 0.045 * sa)
    Cl = (cl_beta * sb * ca - 0.029 * k_damp * p_hat + 0.0095 * r_hat + 0.019 * sa * r_hat
          - 0.052 * k_ctrl * np.sin(da) * (1.0 - 0.8 * alpha) + 0.018 * da * np.abs(da) + 0.0028 * dr)
    Cn = (0.041 * k_lat * sb * ca - 0.047 * sa * sb - 0.0048 * p_hat - 0.039 * k_damp * r_hat
          - 0.0095 * sa * p_hat + 0.0028 * da - 0.036 * k_ctrl * np.sin(dr) + 0.009 * dr * np.abs(dr))

    # lift and drag from the wind-axis view of beta (small): keep the cos(beta) factor of the flow
    return {"CD": CD, "CS": CS, "CL": CL, "Cl": Cl, "Cm": CM, "Cn": Cn}


# --------------------------------------------------------------------------- uncertainty
#: Per coefficient: sigma = (a + r |C|) (1 + k exp(-((M - 1)/0.08)^2)).
COEFFICIENT_UNCERTAINTY = {"CD": (0.003, 0.05), "CS": (0.005, 0.08), "CL": (0.010, 0.05),
                           "Cl": (0.0008, 0.10), "Cm": (0.003, 0.10), "Cn": (0.0008, 0.10)}
TRANSONIC_FACTOR = 1.5
#: Main derivatives: 1 sigma as a fraction of the value, subsonic/supersonic and at M = 1.
DERIVATIVE_UNCERTAINTY = {"CL_alpha": (0.05, 0.12), "CD_0": (0.06, 0.15), "Cm_alpha": (0.20, 0.40),
                          "Cm_q": (0.25, 0.40), "Cm_de": (0.10, 0.20), "CL_de": (0.10, 0.20),
                          "CS_beta": (0.10, 0.20), "Cl_beta": (0.15, 0.30), "Cn_beta": (0.15, 0.30),
                          "Cl_p": (0.25, 0.40), "Cn_r": (0.25, 0.40), "Cl_da": (0.10, 0.20),
                          "Cn_dr": (0.10, 0.20)}


def _sigma(coef: str, C: np.ndarray, M: np.ndarray) -> np.ndarray:
    a, r = COEFFICIENT_UNCERTAINTY[coef]
    return (a + r * np.abs(C)) * (1.0 + TRANSONIC_FACTOR * _gauss(M, 1.0, 0.08))


def derivative_sigma_fraction(name: str, mach) -> np.ndarray:
    """1-sigma of a main derivative as a fraction of its value, against Mach."""
    lo, peak = DERIVATIVE_UNCERTAINTY[name]
    return lo + (peak - lo) * _gauss(np.asarray(mach, float), 1.0, 0.08)


# --------------------------------------------------------------------------- the database
def build_database(vehicle: Vehicle) -> AeroDatabase:
    sweeps = _sweeps()
    parts = []
    for name, grid in sweeps.items():
        rows = grid_rows(grid)
        f = pd.DataFrame(rows, columns=list(COLUMNS[1:10]))
        f.insert(0, "sweep", name)
        parts.append(f)
    frame = pd.concat(parts, ignore_index=True)
    c = engineering_coefficients(*(frame[k].to_numpy() for k in COLUMNS[1:10]))
    M = frame["mach"].to_numpy()
    for k, v in c.items():
        frame[k] = v
    for k, v in c.items():
        frame[f"sigma_{k}"] = _sigma(k, v, M)
    mach_grid = sorted(set(MACH))
    meta = {
        "format": "aerosim.adb", "version": 1, "vehicle": vehicle.name,
        "description": "Synthetic stand-in for the FTB1 preflight aerodynamic database (aerosim.world)",
        "synthetic": True,
        "reference": {"area_m2": vehicle.area_m2, "length_m": vehicle.length_m, "mrp_m": vehicle.mrp_m.tolist()},
        "columns": {"mach": "-", "alpha_rad": "rad", "beta_rad": "rad", "p_hat": "p L / V", "q_hat": "q L / V",
                    "r_hat": "r L / V", "de_rad": "rad", "da_rad": "rad", "dr_rad": "rad",
                    **{k: "- (Eq. 9/21 axes and signs)" for k in c}, **{f"sigma_{k}": "-" for k in c}},
        "sweeps": sweeps,
        "uncertainty": {
            "coefficients": {"model": "sigma = (a + r |C|) (1 + k exp(-((M - 1)/0.08)^2))",
                             "k": TRANSONIC_FACTOR,
                             "values": {k: {"a": a, "r": r} for k, (a, r) in COEFFICIENT_UNCERTAINTY.items()}},
            "derivatives": {"model": "sigma / |value| = lo + (peak - lo) exp(-((M - 1)/0.08)^2)",
                            "mach": mach_grid,
                            "values": {k: {"lo": lo, "peak": pk,
                                           "sigma_fraction": derivative_sigma_fraction(k, mach_grid).round(6).tolist()}
                                       for k, (lo, pk) in DERIVATIVE_UNCERTAINTY.items()}},
        },
        "made_by": "aerosim.world.adb_standin: engineering aerodynamics (Prandtl-Glauert/Ackeret "
                   "compressibility, Polhamus vortex lift, centre-of-pressure shift, slender-body "
                   "lateral trends), not the structured model",
    }
    return AeroDatabase(frame, meta, "synthetic stand-in")


README = """# FTB1 preflight aerodynamic database — synthetic stand-in

CIRA's preflight database of FTB1 is not public. This folder holds a **stand-in** made by
`aerosim world adb` (module `aerosim.world.adb_standin`), from independent engineering
aerodynamics — *not* from the structured model, whose preflight fit would otherwise be exact by
construction:

* compressibility: Prandtl–Glauert subsonic, Ackeret supersonic, each kept finite near Mach 1 and
  blended through it;
* lift: attached-flow normal force plus Polhamus vortex lift;
* drag: zero-lift drag with a drag-divergence rise peaking at Mach 1.03 and Ackeret wave drag
  beyond, plus the drag of the tilted normal force;
* pitching moment about the moment reference point from a centre of pressure that moves aft
  through transonic (C_mα slightly positive subsonic, strongly negative supersonic, as the paper's
  Sec. V.A reports);
* lateral-directional slender-body trends; control effectiveness falling supersonic, with a mild
  loss at large deflection.

Reference values were tuned to the paper's Sec. V.A curves and the preflight column of its Table 1.

Files: `adb.csv` (one row per flow condition, long format, unit-suffixed columns, 1σ per
coefficient) and `adb.json` (vehicle, reference geometry, each sweep's grid, the uncertainty model
of coefficients and main derivatives). Grid: Mach 0.3–1.3 (dense near 1), α −4…16°, β = 2, 4, 6°,
q̂, p̂, r̂ = 0.01, 0.02, elevator −20…15°, aileron ±5, ±10°, rudder ±5…±15°.
"""

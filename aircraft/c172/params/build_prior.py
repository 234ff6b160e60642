"""Build aircraft/c172/params/prior.json: the structured model of a Cessna-172-class trainer.

The numbers are the stability and control derivatives commonly tabulated for this class of
aircraft in textbooks (cruise, about 50 m/s; body axes, per radian), rounded, and so are
public-figure **approximations**, not measured data of any one airframe:

    C_L0 0.31, C_Lalpha 5.14, C_Lq 3.9, C_Lde 0.43;  C_D0 0.031, induced-drag factor k 0.054
    C_m0 -0.015, C_malpha -0.89, C_mq -12.4, C_mde -1.28
    C_Ybeta -0.31, C_Yp -0.037, C_Yr 0.21, C_Ydr 0.187
    C_lbeta -0.089, C_lp -0.47, C_lr 0.096, C_lda -0.178, C_ldr 0.0147
    C_nbeta 0.065, C_np -0.03, C_nr -0.099, C_nda -0.053, C_ndr -0.0657

Conversion to the structured model (Eq. 9-10, 20-21, 29-30) with L = the mean chord c and b the
span: moments are normalised with L, rates with L/V, so a lateral static derivative (per b) is
scaled by b/L and a lateral rate derivative (per pb/2V, per b) by (b/L)^2/2; the pitch-rate ones
(per qc/2V) by 1/2. C_S is positive to the left (Eq. 9): C_S = -C_Y. The drag polar
C_D0 + k (C_L0 + C_Lalpha alpha)^2 becomes F_uu, F_uw, F_ww of C_D. Sign conventions of the
pseudo-controls (vehicle.toml): positive elevator trailing edge down, positive aileron = right
aileron down (rolls left), positive rudder trailing edge left (yaws left).

The vehicle is subsonic only (vehicle.toml ``max_mach = 0.4``): every gain is flat in Mach
(m = 0, g1 = g2 = 0) with Fsup = F0, and only F0 is free. The 1 sigma of each F0 is 15 % of its
value (at least 1e-3): textbook derivatives of a class are that uncertain for one airframe.
There is no preflight database for this vehicle: ``preflight.json`` is this prior.

Run ``python aircraft/c172/params/build_prior.py`` to rewrite both files.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))  # run from a checkout without installing

from aerosim.params import ParameterSet  # noqa: E402

C, B = 1.49, 10.9            # mean chord (L) and span [m], as vehicle.toml
S1, S2 = B / C, (B / C) ** 2 / 2
CL0, CLA, K = 0.31, 5.14, 0.054

GAINS = {
    "CD.F_uu": 0.031 + K * CL0 ** 2,
    "CD.F_uw": 2 * K * CL0 * CLA,
    "CD.F_ww": K * CLA ** 2,
    "CD.F_vv": 0.3,
    "CD.F_e3": 0.1,
    "CL.F_uu": CL0,
    "CL.F_uw": CLA,
    "CL.G_uq": 3.9 / 2,
    "CL.F_e1": 0.43,
    "Cm.F_uu": -0.015,
    "Cm.F_uw": -0.89,
    "Cm.G_uq": -12.4 / 2,
    "Cm.F_e1": -1.28,
    "CS.F_uv": 0.31,
    "CS.G_up": 0.037 * (B / (2 * C)),
    "CS.G_ur": -0.21 * (B / (2 * C)),
    "CS.F_r1": -0.187,
    "Cl.F_uv": -0.089 * S1,
    "Cl.G_up": -0.47 * S2,
    "Cl.G_ur": 0.096 * S2,
    "Cl.F_a1": -0.178 * S1,
    "Cl.F_r1": 0.0147 * S1,
    "Cn.F_uv": 0.065 * S1,
    "Cn.G_up": -0.03 * S2,
    "Cn.G_ur": -0.099 * S2,
    "Cn.F_a1": -0.053 * S1,
    "Cn.F_r1": -0.0657 * S1,
}
FLAT = dict(m=0.0, eps=1.0, h1=0.0, h2=0.0, xi=2.0, g1=0.0, y1=1.0, g2=0.0, y2=1.0, h=10.0)
REL_STD, ABS_STD = 0.15, 1e-3


def build() -> ParameterSet:
    pset = ParameterSet.zeros(
        name="c172 prior (textbook derivatives of the class)",
        description="Cessna-172-class derivatives converted to the structured model, flat in Mach, "
                    "F0 free (aircraft/c172/params/build_prior.py).")
    for gain, f0 in GAINS.items():
        f0 = round(f0, 6)
        pset.set_gain(gain, F0=f0, Fsup=f0, **FLAT)
        pset.set(f"{gain}.F0", std=max(REL_STD * abs(f0), ABS_STD), free=True)
    pset.validate("c172 prior")
    return pset


if __name__ == "__main__":
    prior = build()
    prior.save(HERE / "prior.json")
    pre = prior.copy()
    pre.name = "c172 preflight (= the prior: no database for this vehicle)"
    pre.save(HERE / "preflight.json")
    print(f"wrote {HERE / 'prior.json'} and {HERE / 'preflight.json'}")

"""Build aircraft/ftb1/params/prior.json, the engineering prior of the FTB1 parameter set.

Where the paper's Table 1 gives a preflight value (the F0 or Fsup of a C_D, C_L, C_m gain), that
value is used. Every other number is an engineering assumption chosen to reproduce the trends of
the paper's Sec. V.A (C_L_alpha ~ 4.6/rad at low Mach peaking near M = 1; C_m_alpha slightly
positive subsonic, strongly negative transonic and supersonic; C_D0 rising through the drag
divergence) and the usual signs of a stable lifting body. Moments are normalised with the reference
length L (Eq. 9) and rates with L/V (Eq. 10), so lateral derivatives quoted per span b are scaled by
b/L (static) and (b/L)^2/2 (rates).

This prior is the starting point of the preflight identification (Eq. 32), which fits it to the
preflight database and writes ``preflight.json`` (``aerosim identify preflight``). Run
``python aircraft/ftb1/params/build_prior.py`` to rewrite the JSON; a test checks that the shipped
file matches this script.

Shapes (parameters other than F0, Fsup; see aerosim.mach):

* ``pg``       Prandtl-Glauert-like rise to ~1.7x at M = 1 (m = 1, eps = 0.5, xi = 2)
* ``pg_mild``  mild rise, ~1.2x at M = 1 (m = 1, eps = 2, xi = 2)
* ``rise``     steep drag-divergence rise (m = 1, eps = 0.15, xi = 4)
* ``flat``     constant below M = 1 (m = 0)
* supersonic ``decay``  R = 1/(1 + 0.55 M^2); ``flat`` R = 1;
  ``wave``  R = (1 - 1.08 M)/(1 + M^4), negative (goes with Table 1's negative F1sup^D)
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))  # run from a checkout without installing

from aerosim.params import ParameterSet  # noqa: E402

SUB = {
    "pg": dict(m=1.0, eps=0.5, h1=0.0, h2=0.0, xi=2.0),
    "pg_mild": dict(m=1.0, eps=2.0, h1=0.0, h2=0.0, xi=2.0),
    "rise": dict(m=1.0, eps=0.15, h1=0.0, h2=0.0, xi=4.0),
    "flat": dict(m=0.0, eps=1.0, h1=0.0, h2=0.0, xi=2.0),
}
SUP = {
    "decay": dict(g1=0.0, y1=1.0, g2=0.55, y2=2.0),
    "flat": dict(g1=0.0, y1=1.0, g2=0.0, y2=1.0),
    "wave": dict(g1=-1.08, y1=1.0, g2=1.0, y2=4.0),
}
H = 8.0  # transonic sharpness of Eq. 17 (assumption)

# gain: (F0, Fsup, subsonic shape, supersonic shape).  [T1] = Table 1 preflight value.
GAINS = {
    # ---- C_D (wind axes, positive aft)
    "CD.F_uu": (0.059, -1.29, "rise", "wave"),      # [T1] F10^D, F1sup^D
    "CD.F_uw": (-6e-5, -0.13, "pg", "decay"),       # [T1] F20^D, F2sup^D
    "CD.F_ww": (4.12, 4.81, "pg_mild", "flat"),     # [T1] F30^D, F3sup^D
    "CD.F_vv": (0.5, 0.4, "flat", "flat"),
    "CD.F_e1": (0.02, 0.02, "flat", "flat"),
    "CD.F_e2": (0.3, 0.2, "flat", "flat"),
    "CD.F_e3": (0.4, 0.3, "flat", "flat"),
    "CD.F_a3": (0.3, 0.2, "flat", "flat"),
    "CD.F_r3": (0.2, 0.15, "flat", "flat"),
    # ---- C_L (wind axes, positive up)
    "CL.F_uu": (0.04, -0.32, "flat", "decay"),      # [T1] F10^L, F1sup^L
    "CL.F_uw": (4.41, 8.14, "pg", "decay"),         # [T1] F20^L, F2sup^L
    "CL.F_ww": (0.33, 0.2, "flat", "flat"),         # Polhamus ~1/3 (Sec. V.A)
    "CL.F_vv": (-0.1, -0.08, "flat", "flat"),
    "CL.G_uq": (2.5, 1.8, "flat", "decay"),
    "CL.G_wq": (0.5, 0.3, "flat", "flat"),
    "CL.F_e1": (1.59, 0.86, "pg_mild", "decay"),    # [T1] F90^L, F9sup^L
    "CL.F_e2": (-0.5, -0.3, "flat", "flat"),
    "CL.F_e3": (-1.0, -0.6, "flat", "flat"),
    "CL.A_2": (1.0, 0.6, "flat", "flat"),
    "CL.F_a3": (-0.2, -0.15, "flat", "flat"),
    # ---- C_m (body axes about the MRP, normalised with L)
    "Cm.F_uu": (-0.02, -0.06, "flat", "flat"),      # [T1] F1sup^m; C_m0 < 0 everywhere
    "Cm.F_uw": (0.05, -0.22, "pg", "flat"),         # [T1] F2sup^m; unstable subsonic
    "Cm.F_ww": (-0.1, -0.08, "flat", "flat"),
    "Cm.G_uq": (-4.0, -4.15, "flat", "decay"),      # [T1] F5sup^m
    "Cm.G_wq": (-0.5, -0.4, "flat", "flat"),
    "Cm.F_e1": (-1.2, -1.49, "pg_mild", "decay"),   # [T1] F9sup^m
    "Cm.F_e2": (0.3, 0.2, "flat", "flat"),
    "Cm.F_e3": (0.5, 0.3, "flat", "flat"),
    "Cm.A_2": (-1.0, -0.8, "flat", "flat"),
    "Cm.F_a3": (0.05, 0.04, "flat", "flat"),
    # ---- C_S (wind axes, Eq. 9: positive towards -y, i.e. left)
    "CS.F_uv": (0.8, 0.7, "pg_mild", "decay"),
    "CS.F_vw": (0.3, 0.2, "flat", "flat"),
    "CS.G_up": (0.05, 0.04, "flat", "flat"),
    "CS.G_ur": (-0.5, -0.4, "flat", "flat"),
    "CS.G_wp": (0.1, 0.08, "flat", "flat"),
    "CS.F_a1": (0.02, 0.015, "flat", "flat"),
    "CS.F_r1": (-0.25, -0.15, "pg_mild", "decay"),
    # ---- C_l (body axes, normalised with L)
    "Cl.F_uv": (-0.04, -0.03, "pg_mild", "decay"),
    "Cl.F_vw": (-0.05, -0.04, "flat", "flat"),
    "Cl.G_up": (-0.03, -0.025, "flat", "flat"),
    "Cl.G_ur": (0.01, 0.008, "flat", "flat"),
    "Cl.G_wr": (0.02, 0.015, "flat", "flat"),
    "Cl.F_a1": (-0.05, -0.035, "pg_mild", "decay"),
    "Cl.F_a2": (0.05, 0.03, "flat", "flat"),
    "Cl.F_a3": (0.02, 0.015, "flat", "flat"),
    "Cl.F_r1": (0.003, 0.002, "flat", "flat"),
    # ---- C_n (body axes, normalised with L)
    "Cn.F_uv": (0.04, 0.03, "pg_mild", "decay"),
    "Cn.F_vw": (-0.05, -0.04, "flat", "flat"),
    "Cn.G_up": (-0.005, -0.004, "flat", "flat"),
    "Cn.G_ur": (-0.04, -0.035, "flat", "flat"),
    "Cn.G_wp": (-0.01, -0.008, "flat", "flat"),
    "Cn.F_a1": (0.003, 0.002, "flat", "flat"),
    "Cn.F_r1": (-0.035, -0.025, "pg_mild", "decay"),
    "Cn.F_r3": (0.01, 0.008, "flat", "flat"),
}

REL_STD = 0.10   # 1-sigma of F0, Fsup: 10 % of the value (assumption) ...
ABS_STD = 1e-3   # ... and at least this


def build() -> ParameterSet:
    pset = ParameterSet.zeros(
        name="FTB1 engineering prior",
        description="Table 1 preflight values where given; assumed shapes and other gains "
                    "(aircraft/ftb1/params/build_prior.py). The start of the preflight fit.")
    for gain, (f0, fsup, sub, sup) in GAINS.items():
        pset.set_gain(gain, F0=f0, Fsup=fsup, h=H, **SUB[sub], **SUP[sup])
    for gi in range(pset.values.shape[0]):
        for pname in ("F0", "Fsup"):
            name = f"{pset.names()[gi * 12].rpartition('.')[0]}.{pname}"
            v = pset.value(name)
            pset.set(name, std=max(REL_STD * abs(v), ABS_STD), free=True)
    return pset


if __name__ == "__main__":
    out = HERE / "prior.json"
    build().save(out)
    print(f"wrote {out}")

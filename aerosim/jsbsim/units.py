"""Exact SI <-> English unit factors for the JSBSim boundary.

JSBSim works in ft, lbf, slug inside functions; its own XML unit conversions are slightly inexact
(../shared/notes/jsbsim.md), so the writer converts in Python with these exact definitions.
"""

FT = 0.3048                 # m per ft (exact)
IN = 0.0254                 # m per in (exact)
LBM = 0.45359237            # kg per lbm (exact)
G0 = 9.80665                # m/s^2, standard gravity (exact)
LBF = LBM * G0              # N per lbf
SLUG = LBF / FT             # kg per slug (lbf s^2 / ft)
SLUG_FT2 = SLUG * FT * FT   # kg m^2 per slug ft^2
PSF = LBF / (FT * FT)       # Pa per lbf/ft^2
LBF_FT = LBF * FT           # N m per lbf ft

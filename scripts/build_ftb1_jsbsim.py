"""Regenerate the shipped JSBSim aircraft files of FTB1 in aircraft/ftb1/jsbsim/.

One file per aerodynamics mode, from aircraft/ftb1/vehicle.toml and params/preflight.json, each
validated against the numpy model before it is written (aerosim.jsbsim.build). A test checks that
the shipped files equal what this script writes, byte for byte.

    python scripts/build_ftb1_jsbsim.py
"""

from __future__ import annotations

import sys
from pathlib import Path

FTB1 = Path(__file__).resolve().parents[1] / "aircraft" / "ftb1"
MODES = ("analytic", "tabulated", "callback")
TABLE_TOLERANCE = 1e-4


def main() -> int:
    from aerosim.jsbsim.build import write_aircraft
    from aerosim.params import ParameterSet
    from aerosim.vehicle import Vehicle

    vehicle = Vehicle.load(FTB1)
    params = ParameterSet.load(FTB1 / "params" / "preflight.json")
    for mode in MODES:
        built = write_aircraft(vehicle, params, mode, FTB1 / "jsbsim", tol=TABLE_TOLERANCE)
        r = built.report
        print(f"{built.path.relative_to(FTB1.parent.parent)}: {mode}, max relative coefficient error "
              f"{r.max_rel_coeff_error:.2e}, forces/moments {r.max_rel_force_error:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

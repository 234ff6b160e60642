"""Refit the shipped FTB1 preflight parameter set to the shipped database (Eq. 32).

    python scripts/build_ftb1_preflight.py

Fits aircraft/ftb1/params/prior.json to aircraft/ftb1/adb/ with aerosim.ident.preflight and writes
aircraft/ftb1/params/preflight.json; the same as ``aerosim identify preflight`` (the converged MAP
fit). A slow test checks the shipped file is what this writes. The synthetic world's truth does not
follow this file: it starts from its own copy, aircraft/ftb1/world/truth_base.json, made by this
script when the world was.
"""

from __future__ import annotations

import sys
from pathlib import Path

FTB1 = Path(__file__).resolve().parents[1] / "aircraft" / "ftb1"


def build():
    from aerosim.adb import AeroDatabase
    from aerosim.ident.preflight import fit_preflight
    from aerosim.params import ParameterSet

    db = AeroDatabase.load(FTB1 / "adb")
    prior = ParameterSet.load(FTB1 / "params" / "prior.json")
    params, report = fit_preflight(db, prior)
    params.name = "FTB1 preflight (fit to the database)"
    params.description = ("aircraft/ftb1/params/prior.json fitted to aircraft/ftb1/adb/ (Eq. 32, MAP, "
                          "scripts/build_ftb1_preflight.py); 1-sigma from the database's uncertainty model.")
    return params, report


def main() -> int:
    params, report = build()
    params.save(FTB1 / "params" / "preflight.json")
    print(report.markdown())
    print(f"wrote {FTB1 / 'params' / 'preflight.json'} ({report.seconds:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

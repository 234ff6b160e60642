"""Diagnose a synthetic DTFT1 flight that carries an effect the model lacks (Python API).

    python scripts/diagnose_dtft1.py [EFFECT] [OUT_DIR]      # EFFECT default: unsteady

Identifies a model on a clean DTFT1 flight, flies a second DTFT1 with EFFECT in the truth
(aerosim.world), and asks aerosim.gap where the replay's gap lies, which candidate effect explains
it and how far the held-out gap shrinks. Writes the report and its figures to OUT_DIR.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(effect: str, out: Path) -> int:
    from aerosim.fileio import atomic_write_text
    from aerosim.gap import diagnose
    from aerosim.gap.report import markdown, plot_before_after, plot_hysteresis, plot_ranking, plot_residual_map
    from aerosim.ident.postflight import identify_flight
    from aerosim.params import ParameterSet
    from aerosim.report import save_figure
    from aerosim.vehicle import Vehicle
    from aerosim.world import fly

    vehicle = Vehicle.load(ROOT / "aircraft" / "ftb1")
    preflight = ParameterSet.load(ROOT / "aircraft" / "ftb1" / "params" / "preflight.json")
    model = identify_flight(fly("dtft1", ["turbulence=1"], seed=100).measured, vehicle, preflight).params
    flight = fly("dtft1", [effect, "turbulence=1"], seed=3).measured     # the world's truth stays here
    diag = diagnose(flight, vehicle, model, start=17.0, end=45.0, progress=print)
    out.mkdir(parents=True, exist_ok=True)
    save_figure(plot_residual_map(diag), out / "residual_map.png")
    save_figure(plot_ranking(diag), out / "ranking.png")
    save_figure(plot_before_after(diag), out / "before_after.png")
    save_figure(plot_hysteresis(diag, vehicle), out / "hysteresis.png")
    atomic_write_text(out / "report.md", markdown(diag, f"synthetic DTFT1 with {effect}"))
    print(f"answer: {' + '.join(s.name for s in diag.accepted) or 'none'}  ({diag.seconds:.0f} s); wrote {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "unsteady",
                  Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "out" / "diagnose"))

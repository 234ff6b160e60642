"""Replay a synthetic DTFT1 flight with the preflight and the identified parameters (Python API).

    python scripts/replay_dtft1.py [OUT_DIR]

Flies a seeded synthetic DTFT1 (aerosim.world), identifies it (aerosim.ident.postflight), then
replays 17-44 s open loop with both parameter sets, restarting every 5 s from the step-1
reconstruction, and writes the Fig. 15-style plot, the residuals and the metrics.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(out: Path) -> int:
    from aerosim.ident.postflight import identify_flight
    from aerosim.params import ParameterSet
    from aerosim.replay import compare, plot_replays, plot_residuals, replay
    from aerosim.report import save_figure
    from aerosim.vehicle import Vehicle
    from aerosim.world import fly

    vehicle = Vehicle.load(ROOT / "aircraft" / "ftb1")
    preflight = ParameterSet.load(ROOT / "aircraft" / "ftb1" / "params" / "preflight.json")
    flight = fly("dtft1", seed=11).measured
    ident = identify_flight(flight, vehicle, preflight)
    rec = ident.reconstruction.frame
    runs = [replay(flight, vehicle, p, 17.0, 44.0, window=5.0, label=label, reconstruction=rec)
            for p, label in ((preflight, "preflight"), (ident.params, "identified"))]
    metrics = compare(flight, runs)
    out.mkdir(parents=True, exist_ok=True)
    save_figure(plot_replays(flight, runs, "Synthetic DTFT1, 17-44 s, restarted every 5 s"), out / "replay.png")
    save_figure(plot_residuals(flight, runs), out / "residuals.png")
    print(metrics.pivot(index="channel", columns="params", values="tic").round(4).to_string())
    print(f"wrote {out}/replay.png, {out}/residuals.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "out" / "replay_dtft1"))

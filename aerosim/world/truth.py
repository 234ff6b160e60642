"""The truth parameter set: the world's preflight set off by its own uncertainty, with the
paper's Table 1 postflight values on top.

A real vehicle differs from its preflight database everywhere, not only where a flight happens to
identify it: every free parameter of the truth is the base value moved by one seeded normal draw
of its 1 sigma (the database's uncertainty), so the gains a flight cannot identify are wrong in the
prior as they would be on the real vehicle. Table 1 of the paper then lists, for the gains DTFT1
could identify, the preflight value and the postflight estimate with its standard deviation: the
truth holds the postflight estimates.

The base the draw starts from is the world's own (:func:`world_base`): for FTB1 the file
``aircraft/ftb1/world/truth_base.json``, the shipped preflight set as it was when the world was
made (the converged MAP fit; its Table 1 gains are near the paper's preflight column, so the
postflight values sit on gains of the paper's shapes). The real vehicle does not change when the
preflight fit is redone: a refitted ``params/preflight.json`` moves where identification starts,
not the flights. An aircraft folder without ``world/truth_base.json`` (a user's own, c172) has its
``params/preflight.json`` as the base, and no Table 1.

Earlier worlds set the Table 1 gains to the base value times postflight/preflight, on a base from
the plain least-squares fit. Its gains run along flat valleys of the database fit (C_D's supersonic
u^2 gain -4.5 against the paper's -1.29, compensated by the ww gain's 11.9 against 4.81), where a
ratio means nothing, and a refit on another CPU moved them: identified from that refit, 7 of 12 of
the study's Table 1 were within 2 corrected sigma of the truth.
"""

from __future__ import annotations

from pathlib import Path

from ..catalog import table1_gain
from ..params import ParameterSet

#: The world's own files in an aircraft folder: the truth's base, before the draw.
TRUTH_BASE = Path("world") / "truth_base.json"


def world_base_path(aircraft_dir) -> Path:
    """The parameter file the world's truth and its FCS design start from (module docstring)."""
    own = Path(aircraft_dir) / TRUTH_BASE
    return own if own.is_file() else Path(aircraft_dir) / "params" / "preflight.json"


def world_base(aircraft_dir) -> ParameterSet:
    """The parameter set at :func:`world_base_path`."""
    return ParameterSet.load(world_base_path(aircraft_dir))


def world_truth(aircraft_dir, draw: bool = True) -> ParameterSet:
    """The truth :func:`aerosim.world.fly` flies the aircraft folder with: :func:`truth_parameters`
    of its world base, drawn for the vehicle's name."""
    from ..vehicle import Vehicle

    return truth_parameters(world_base(aircraft_dir), Vehicle.load(aircraft_dir).name, draw)


#: Table 1: symbol -> (preflight, postflight, postflight 1 sigma), ../shared/notes/ftb1.md.
TABLE1: dict[str, tuple[float, float, float]] = {
    "F10^D": (0.059, 0.048, 0.001), "F1sup^D": (-1.29, -1.18, 0.005),
    "F20^D": (-6e-5, 2e-4, 1e-5), "F2sup^D": (-0.13, -0.30, 0.02),
    "F30^D": (4.12, 3.11, 0.05), "F3sup^D": (4.81, 6.32, 0.11),
    "F10^L": (0.04, 5e-4, 1e-4), "F1sup^L": (-0.32, 0.19, 0.003),
    "F20^L": (4.41, 4.04, 0.001), "F2sup^L": (8.14, 7.97, 0.015),
    "F90^L": (1.59, 1.23, 0.001), "F9sup^L": (0.86, 0.70, 0.006),
    "F1sup^m": (-0.06, 0.004, 0.007), "F2sup^m": (-0.22, -0.17, 0.01),
    "F5sup^m": (-4.15, -6.79, 4.56), "F9sup^m": (-1.49, -0.98, 0.07),
}


def table1_ratios() -> dict[str, float]:
    """Full parameter name (``CL.F_uw.Fsup``) -> postflight / preflight of Table 1."""
    out = {}
    for symbol, (pre, post, _) in TABLE1.items():
        gain, param = table1_gain(symbol)
        out[f"{gain}.{param}"] = post / pre
    return out


def table1_postflight() -> dict[str, float]:
    """Full parameter name (``CL.F_uw.Fsup``) -> the postflight estimate of Table 1."""
    out = {}
    for symbol, (_, post, _) in TABLE1.items():
        gain, param = table1_gain(symbol)
        out[f"{gain}.{param}"] = post
    return out


def truth_parameters(preflight: ParameterSet, vehicle: str = "ftb1", draw: bool = True) -> ParameterSet:
    """The truth of a base set ``preflight`` (:func:`world_base`): every free parameter moved by a
    normal draw of its 1 sigma, from a generator seeded by the vehicle's name (the same vehicle
    always has the same truth); for FTB1 the Table 1 parameters then set to the paper's postflight
    estimates.

    ``draw=False`` leaves out the draw (FTB1: the base with the Table 1 postflight values alone, the
    world built in the model's image).
    """
    truth = _drawn_truth(preflight, vehicle) if draw else preflight.copy()
    if vehicle != "ftb1":
        return truth
    truth.name = ("truth (preflight + one draw of its 1 sigma, Table 1 postflight values on top)" if draw
                  else "truth (preflight with the Table 1 postflight values)")
    truth.description = ("Synthetic-world truth: " + (preflight.name or "preflight")
                         + (" with every free parameter moved by N(0, std) and" if draw else " with")
                         + " the Table 1 parameters at the paper's postflight estimates.")
    for name, value in table1_postflight().items():
        truth.set(name, value)
    truth.validate("truth parameter set")
    return truth


def _drawn_truth(preflight: ParameterSet, vehicle: str) -> ParameterSet:
    import hashlib

    import numpy as np

    seed = int.from_bytes(hashlib.sha256(vehicle.encode()).digest()[:8], "little")
    rng = np.random.default_rng(seed)
    truth = preflight.copy()
    truth.name = f"truth of {vehicle} (preflight + one draw of its 1 sigma)"
    truth.description = "Synthetic-world truth: each free parameter of the preflight set moved by N(0, std)."
    for name in preflight.free_names:
        truth.set(name, preflight.value(name) + preflight.std[preflight.index(name)] * float(rng.standard_normal()))
    truth.validate("truth parameter set")
    return truth

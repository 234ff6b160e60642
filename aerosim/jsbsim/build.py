"""Write a validated aircraft file: generate, probe in a child process, then publish atomically.

Nothing unvalidated is handed out: the file is written under a temporary name next to its
destination, loaded and checked by :func:`aerosim.jsbsim.validate.validate_aircraft`, and only then
renamed into place. A failed check raises :class:`~aerosim.errors.JSBSimError` and leaves no file.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

from ..errors import JSBSimError
from ..fileio import atomic_write_text
from ..params import ParameterSet
from ..vehicle import Vehicle
from .validate import ValidationReport, validate_aircraft
from .xmlwriter import GeneratedAircraft, generate


@dataclass
class AircraftFile:
    """A published aircraft file.

    Attributes
    ----------
    path : Path — ``<out_dir>/<name>.xml``
    generated : GeneratedAircraft
    report : ValidationReport or None (None when validation was switched off)
    """

    path: Path
    generated: GeneratedAircraft
    report: ValidationReport | None

    def summary(self) -> dict:
        g = self.generated
        out = {"mode": g.mode, "file": str(self.path), "active_gains": len(g.active_gains)}
        if g.mode == "tabulated":
            errs = [t.max_abs_error / t.scale for t in g.tabulation.values() if t.scale > 0]
            out.update(tolerance_rel=g.tol, max_table_error_rel=max(errs) if errs else 0.0,
                       breakpoints=int(sum(t.mach.size for t in g.tabulation.values())))
        if self.report is not None:
            out.update(self.report.as_dict())
        return out


def write_aircraft(vehicle: Vehicle, params: ParameterSet | None, mode: str, out_dir,
                   tol: float = 1e-4, validate: bool = True, n_states: int = 64,
                   dispersion: tuple[str, ...] = (), increments=(), follow=()) -> AircraftFile:
    """Generate, validate and publish the aircraft file of ``mode`` in ``out_dir``.

    ``params`` is validated first (a bad parameter set never reaches JSBSim). A callback-mode file
    has no parameters in it, but its validation feeds it from ``params`` when given. ``dispersion``:
    gains whose F0, Fsup can be changed at run time; ``increments``: (coefficient, state) pairs of
    run-time coefficient increments linear in the states, or True for all; ``follow``: axes a
    one-axis fit drives by their measured states (both: see :func:`~.xmlwriter.generate`).
    """
    gen = generate(vehicle, params, mode, tol, dispersion, increments, follow)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    final = out_dir / f"{gen.name}.xml"
    report = None
    if validate:
        with tempfile.TemporaryDirectory(prefix=".aerosim-xml-", dir=out_dir) as tmp:
            trial = Path(tmp) / f"{gen.name}.xml"
            trial.write_text(gen.xml, encoding="utf-8")
            params_path = None
            if params is not None:
                params_path = Path(tmp) / "params.json"
                params.save(params_path)
            if mode == "callback" and params is None:
                raise JSBSimError("validating a callback-mode file needs a parameter set to feed it")
            report = validate_aircraft(trial, vehicle, params, gen, n_states, params_path)
        if not report.passed:
            raise JSBSimError(f"{final}: generated file failed validation: " + "; ".join(report.failures))
    atomic_write_text(final, gen.xml)
    return AircraftFile(final, gen, report)


__all__ = ["AircraftFile", "write_aircraft"]

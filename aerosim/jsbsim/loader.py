"""Loading JSBSim models safely: quietly, from the project's own folder, with JSBSim's messages kept.

JSBSim prints to the process's stdout/stderr from C++, returns False instead of raising when a
load fails, and can abort the whole process on some bad inputs (../shared/notes/jsbsim.md). So:
:func:`load_fdm` redirects file descriptors 1 and 2 while JSBSim runs and puts what it said into
the exception; :func:`check_loads_in_subprocess` first loads the file in a child process, so a
crash there becomes a :class:`~aerosim.errors.JSBSimError`, never a crash of the caller.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from ..errors import JSBSimError

#: Integrator choices of JSBSim (simulation/integrator/...): 5 = Adams-Bashforth 4.
INTEGRATORS = {"rect": 1, "trapezoidal": 2, "ab2": 3, "ab3": 4, "ab4": 5, "buss1": 6, "buss2": 7, "ab5": 8}
INTEGRATOR_PROPS = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
                    "simulation/integrator/position/rotational", "simulation/integrator/position/translational")


@contextlib.contextmanager
def captured_output():
    """Redirect fds 1 and 2 into a temporary file; yields a list that receives the text."""
    sys.stdout.flush()
    sys.stderr.flush()
    out: list[str] = []
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        saved = os.dup(1), os.dup(2)
        try:
            os.dup2(tmp.fileno(), 1)
            os.dup2(tmp.fileno(), 2)
            yield out
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            except Exception:  # noqa: BLE001 - never mask the body's exception
                pass
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
            tmp.seek(0)
            out.append(tmp.read().decode("utf-8", "replace"))


def _tail(text: str, n: int = 12) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.strip().startswith("JSBSim startup")]
    lines = [ln for ln in lines if "JSBSim Flight Dynamics Model" not in ln and "[JSBSim-ML" not in ln]
    return " | ".join(lines[-n:])


def load_fdm(xml_path: str | os.PathLike, dt: float, integrator: str = "ab4"):
    """Create an FGFDMExec and load ``xml_path`` (an aircraft file in a folder of its own).

    The model is looked up in the file's folder only (never JSBSim's package data). Raises
    :class:`JSBSimError` with JSBSim's own message when the load fails.
    """
    import jsbsim

    xml_path = Path(xml_path).resolve()
    if not xml_path.is_file():
        raise JSBSimError(f"{xml_path}: aircraft file not found")
    if integrator not in INTEGRATORS:
        raise JSBSimError(f"unknown integrator {integrator!r}; expected one of {', '.join(INTEGRATORS)}")
    if not dt > 0:
        raise JSBSimError(f"time step must be > 0, got {dt!r}")
    error = None
    with captured_output() as said:
        fdm = jsbsim.FGFDMExec(str(xml_path.parent))
        fdm.set_debug_level(0)
        # before the load: flight-control components (actuator rate limits, lags) take the step
        # size when they are built; set later, they would integrate with JSBSim's default 1/120 s
        fdm.set_dt(dt)
        fdm.set_aircraft_path(str(xml_path.parent))
        try:
            ok = fdm.load_model(xml_path.stem, False)
        except Exception as exc:  # noqa: BLE001 - JSBSim 1.3 raises its own types on some errors
            ok, error = False, exc
    if not ok:
        said_text = _tail(said[0]) or (str(error).strip().replace("\n", " | ") if error else "") or "no message"
        raise JSBSimError(f"{xml_path}: JSBSim could not load the model: {said_text}")
    if fdm.get_delta_t() != dt:
        raise JSBSimError(f"{xml_path}: JSBSim did not keep the step size {dt!r} s")
    for prop in INTEGRATOR_PROPS:
        fdm[prop] = INTEGRATORS[integrator]
    return fdm


def check_loads_in_subprocess(xml_path: str | os.PathLike, timeout: float = 60.0) -> None:
    """Load the file in a child process; a failure or crash there becomes a :class:`JSBSimError`."""
    code = ("import sys; from aerosim.jsbsim.loader import load_fdm; load_fdm(sys.argv[1], 0.01); "
            "print('AEROSIM-LOAD-OK')")
    proc = subprocess.run([sys.executable, "-c", code, str(xml_path)], capture_output=True,
                          text=True, timeout=timeout)
    if proc.returncode == 0 and "AEROSIM-LOAD-OK" in proc.stdout:
        return
    said = _tail(proc.stdout + "\n" + proc.stderr)
    if proc.returncode < 0:
        raise JSBSimError(f"{xml_path}: JSBSim crashed loading the model (signal {-proc.returncode}): "
                          f"{said or 'no message'}")
    raise JSBSimError(f"{xml_path}: {said or 'JSBSim could not load the model'}")

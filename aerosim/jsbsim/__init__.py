"""FTB1 in JSBSim: generated aircraft files, the Python-callback coupling and the open-loop simulator.

* :func:`write_aircraft` — a validated aircraft file (``analytic``, ``tabulated`` or ``callback``)
  from a vehicle and a parameter set (:mod:`.xmlwriter`, :mod:`.validate`, :mod:`.build`);
* :class:`Simulator` — open-loop runs: initial conditions, prescribed surfaces, external force and
  moment, a recorder of canonical channels (:mod:`.simulator`, :mod:`.callback`).

JSBSim integrates the equations of motion; aerosim only supplies the aerodynamics and the inputs.
"""

from .build import AircraftFile, write_aircraft
from .simulator import EXTERNAL_INPUTS, SimulationError, SimulationResult, Simulator
from .xmlwriter import MODES, GeneratedAircraft, generate

__all__ = ["AircraftFile", "write_aircraft", "Simulator", "SimulationResult", "SimulationError",
           "EXTERNAL_INPUTS", "MODES", "GeneratedAircraft", "generate"]

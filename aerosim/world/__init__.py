"""The synthetic world: the documented stand-in for CIRA's preflight database and DTFT flights.

CIRA's preflight aerodynamic database and the DTFT1 flight data are not public. This package
makes both: a database from independent engineering aerodynamics (:mod:`.adb_standin`), and
flights of a *truth* vehicle — the structured model with the paper's Table 1 corrections
(:mod:`.truth`), optionally with physical effects a model may lack (:mod:`.effects`) — flown in
JSBSim by a flight-control system along the DTFT1 or DTFT2 profile (:mod:`.missions`, :mod:`.fcs`)
and measured by noisy sensors (:mod:`.sensors`), on request under the hardships of a real flight
test (:mod:`.hardships`).

**The wall.** Only this package knows the truth. Identification, replay and diagnosis read what a
flight test would give them — the measured flight, the vehicle description, the database — and no
module outside ``aerosim.world`` imports it (a test enforces this). The truth of a flight is written
to a separate file that only this package and the tests read.
"""

from .effects import EFFECTS, Effect, parse_effect
from .flight import SCENARIOS, Flight, fly
from .truth import TABLE1, truth_parameters, world_base, world_truth

__all__ = ["EFFECTS", "Effect", "parse_effect", "SCENARIOS", "Flight", "fly", "TABLE1", "truth_parameters",
           "world_base", "world_truth"]

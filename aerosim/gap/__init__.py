"""Sim-to-real gap diagnosis: where the gap lies, which unmodelled effect causes it, how far it shrinks.

Sees only flight data, the vehicle and a parameter set (never :mod:`aerosim.world`); see
:func:`diagnose`. The benchmark that scores it on withheld-effect flights is :mod:`aerosim.gap.bench`.
"""

from .candidates import CANDIDATES
from .diagnose import Diagnosis, diagnose

__all__ = ["CANDIDATES", "Diagnosis", "diagnose"]

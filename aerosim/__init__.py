"""aerosim: the fully structured aerodynamic model of a re-entry test vehicle, in and around JSBSim.

Layers (../DESIGN.md): equation-level functions (:mod:`aerosim.mach`, :mod:`aerosim.catalog`) →
domain objects (:class:`ParameterSet`, :class:`Vehicle`, :class:`StructuredAeroModel`) → pipelines
(JSBSim coupling, identification, replay, diagnosis).
"""

from .aero import AeroCoefficients, AeroState, ModelJacobian, StructuredAeroModel, wind_to_body
from .catalog import CATALOG, COEFFICIENTS, GAIN_NAMES
from .errors import AerosimError, JSBSimError, ParameterError, StateError, VehicleError
from .mach import PARAM_NAMES, mach_function, mach_function_jacobian
from .params import ParameterSet

__version__ = "0.1.0"

__all__ = [
    "AeroCoefficients", "AeroState", "ModelJacobian", "StructuredAeroModel", "wind_to_body",
    "CATALOG", "COEFFICIENTS", "GAIN_NAMES", "AerosimError", "JSBSimError", "ParameterError",
    "StateError", "VehicleError", "PARAM_NAMES", "mach_function", "mach_function_jacobian",
    "ParameterSet",
]

"""Exceptions raised by aerosim.

Every error that bad input can cause derives from :class:`AerosimError`, and its message names the
file, field, channel, parameter or row at fault and says what was expected. The CLI turns these into
one-line messages and exit code 2.
"""

from __future__ import annotations


class AerosimError(ValueError):
    """Base class of every input error aerosim reports to its user."""


class ParameterError(AerosimError):
    """A parameter set (or one gain of it) is malformed or physically invalid."""


class VehicleError(AerosimError):
    """A vehicle description (vehicle.toml) is malformed."""


class StateError(AerosimError):
    """An aerodynamic state (Mach, angles, rates, deflections) is malformed."""


class JSBSimError(AerosimError):
    """JSBSim refused to load or run a model, or a run went non-finite."""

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


def did_you_mean(key: str, known) -> str:
    """`` (did you mean 'mass_kg'?)`` for the known key nearest to ``key``, or ``''``."""
    import difflib

    close = difflib.get_close_matches(str(key), [str(k) for k in known], n=1, cutoff=0.5)
    return f" (did you mean {close[0]!r}?)" if close else ""


def check_keys(table, known, where: str, error=AerosimError) -> None:
    """Refuse keys of ``table`` not in ``known``, naming ``where`` and the nearest known key."""
    known = tuple(known)
    for key in table:
        if key not in known:
            raise error(f"{where}: unknown key {key!r}{did_you_mean(key, known)}; known keys are "
                        f"{', '.join(known)}")

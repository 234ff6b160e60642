"""``python -m aerosim.cli``: the same as the ``aerosim`` command."""

from . import console

console()

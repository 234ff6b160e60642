"""``python -m aerosim.cli``: the same as the ``aerosim`` command."""

import sys

from . import main

sys.exit(main())

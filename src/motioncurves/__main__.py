"""``python -m motioncurves`` is the ``motioncurves`` command."""

import sys

from .cli import main

sys.exit(main())

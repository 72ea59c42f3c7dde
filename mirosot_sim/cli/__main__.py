"""``python -m mirosot_sim.cli`` is the ``mirosot`` command."""

import sys

from mirosot_sim.cli import main

sys.exit(main())

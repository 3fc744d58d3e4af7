"""``python -m caterpillar_mj.render TRAJECTORY.npz OUT.mp4 [...]``: see :func:`.cli.main`."""

import sys

from .cli import main

sys.exit(main())

"""``python -m roomcanvas_demo``: the demo's command line (see ``roomcanvas_demo.cli``)."""

import sys

from .cli import main

sys.exit(main())

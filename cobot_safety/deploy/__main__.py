"""`python -m cobot_safety.deploy` (see the package's docstring)."""

import sys

from cobot_safety.deploy.cli import main

sys.exit(main())

"""`python -m cobot_safety.launch` is cobot-launch."""

import sys

from cobot_safety.launch.cli import main

sys.exit(main())

"""``python -m cobot_safety.ur_adapter [--live] [--config DIR] [--ur-config FILE] [--without-light-curtain]``."""

from cobot_safety.ur_adapter.node import main

if __name__ == "__main__":
    raise SystemExit(main())

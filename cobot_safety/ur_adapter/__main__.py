"""``python -m cobot_safety.ur_adapter [--live] [--config DIR] [--ur-config FILE]``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cobot_safety.node_common import add_common
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.ur_adapter.calls import DriverMissing
from cobot_safety.ur_adapter.node import UrAdapterNode

EXIT_DRIVER_MISSING = 3


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description="the safety controller's channels onto the UR driver"))
    parser.add_argument("--ur-config", type=Path, default=None, help="the wiring file (default: the folder's ur.yaml)")
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        return hosted_process(build_parser(), UrAdapterNode, argv)
    except DriverMissing as exc:
        print(f"ur_adapter: error: {exc}", file=sys.stderr)
        return EXIT_DRIVER_MISSING


if __name__ == "__main__":
    raise SystemExit(main())

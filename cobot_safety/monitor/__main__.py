"""The online monitor: `python -m cobot_safety.monitor --replay BAG [--json]` (or as a node of the graph).

--replay feeds a recorded bag through the monitor, message by message in
log-time order, and prints the verdicts as `python -m cobot_safety.verify`
prints them (with --json one object per bag).  Exit status as the verifier's:
0 everything passes; 1 a FAIL or an INCONCLUSIVE; 2 bad input (a bag it
cannot read, a topic of the wrong type, a properties file the monitor cannot
evaluate online, with file:line and why).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Sequence

from cobot_safety.config.location import ConfigNotFound
from cobot_safety.model.source import ModelError
from cobot_safety.node_common import SAFETY_CONTROLLER

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.monitor", description=__doc__.splitlines()[0])
    p.add_argument("--replay", type=Path, nargs="+", metavar="BAG", required=True, help="bags to feed through the monitor")
    p.add_argument("--props", default=None, help="the properties file (default: config/properties/runtime.yaml)")
    p.add_argument("--interface", default=None, help="the topic map the bag was recorded with (default: config/interface.yaml)")
    p.add_argument("--controller-name", default=SAFETY_CONTROLLER, help="the node name of the safety controller")
    p.add_argument("--json", action="store_true", help="one JSON object per bag")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from cobot_safety.monitor.core import Monitor
    from cobot_safety.monitor.replay import replay
    from cobot_safety.verify.run import lines, shipped_plan
    from cobot_safety.verify.trace import BadBag

    try:
        plan = shipped_plan(args.props, args.interface, args.controller_name)
        Monitor(plan)  # a file the monitor cannot evaluate online is refused before any bag
    except (ModelError, ConfigNotFound) as exc:
        print(f"monitor: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    ok = True
    for bag in args.replay:
        try:
            result, _ = replay(bag, plan)
        except BadBag as exc:
            print(f"monitor: error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        ok = ok and result.verdict == "PASS"
        print(json.dumps(result.to_json(), sort_keys=True) if args.json else "\n".join(lines(result)), flush=True)
    return 0 if ok else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())

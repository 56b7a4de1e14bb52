"""Verify recorded bags against the runtime properties: `python -m cobot_safety.verify BAG [BAG ...]`.

For every bag and property it prints PASS, FAIL (with the sim time of the
first violation and the signals around it) or INCONCLUSIVE (an obligation
still open when the trace ends).  --json prints one JSON object per bag.
Exit status: 0 everything passes; 1 a FAIL or an INCONCLUSIVE; 2 bad input
(an unreadable, truncated or empty bag, an unknown message type, a bad
property file, a signal a property needs that the bag lacks): a one-line
error per bad input, and nothing else.
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Sequence

from cobot_safety.config.location import ConfigNotFound
from cobot_safety.model.source import ModelError
from cobot_safety.node_common import SAFETY_CONTROLLER

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cobot_safety.verify", description=__doc__.splitlines()[0])
    p.add_argument("bags", nargs="+", type=Path, metavar="BAG")
    p.add_argument("--props", default=None, help="the properties file (default: config/properties/runtime.yaml)")
    p.add_argument("--interface", default=None, help="the topic map the bag was recorded with (default: config/interface.yaml)")
    p.add_argument("--remap", action="append", default=[], metavar="FROM:=TO",
                   help="a topic remap the bag was recorded with (as run_graph's and deploy's)")
    p.add_argument("--controller-name", default=SAFETY_CONTROLLER, help="the node name of the safety controller")
    p.add_argument("--json", action="store_true", help="one JSON object per bag")
    p.add_argument("--jobs", type=int, default=1, help="bags verified in parallel")
    return p


def _one(job: tuple[str, str | None, str | None, str, tuple[str, ...]]) -> tuple[str, dict | None, str | None]:
    """Verify one bag in a worker: (bag, result as JSON with its text, error)."""
    from cobot_safety.verify.run import lines, shipped_plan, verify
    from cobot_safety.verify.trace import BadBag

    bag, props, interface, controller, remaps = job
    try:
        result = verify(Path(bag), shipped_plan(props, interface, controller, remaps))
    except BadBag as exc:
        return bag, None, str(exc)
    return bag, {**result.to_json(), "_text": lines(result)}, None


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.jobs < 1:
        print(f"verify: error: --jobs: expected at least 1, found {args.jobs}", file=sys.stderr)
        return EXIT_BAD_INPUT
    from cobot_safety.verify.run import shipped_plan

    try:
        # a bad property file or remap is one error, not one per bag
        shipped_plan(args.props, args.interface, args.controller_name, tuple(args.remap))
    except (ModelError, ConfigNotFound, ValueError) as exc:
        print(f"verify: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    jobs = [(str(b), args.props, args.interface, args.controller_name, tuple(args.remap)) for b in args.bags]
    if args.jobs > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(max_workers=min(args.jobs, len(jobs))) as pool:
            results = list(pool.map(_one, jobs))
    else:
        results = [_one(j) for j in jobs]
    errors = [e for _, _, e in results if e is not None]
    if errors:
        for error in errors:
            print(f"verify: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    ok = True
    for _, data, _ in results:
        assert data is not None
        text = data.pop("_text")
        ok = ok and data["verdict"] == "PASS"
        print(json.dumps(data, sort_keys=True) if args.json else "\n".join(text), flush=True)
    return 0 if ok else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())

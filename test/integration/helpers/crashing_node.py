"""run_graph with one node's step raising at a sim time: a bug in a node, as a real one would crash.

Usage: python -m crashing_node NODE SECONDS -- RUN_GRAPH_ARGS...  The node's class (the one
run_graph's graph names for NODE) raises RuntimeError in its first step at or after SECONDS;
everything else is the real run_graph.  With --compose the crash happens inside the one process.
"""

from __future__ import annotations

import importlib
import sys
from typing import Any

from cobot_safety import run_graph
from cobot_safety.run.graph import NODES


def main() -> int:
    node, at, separator, *rest = sys.argv[1:]
    assert separator == "--", "usage: crashing_node NODE SECONDS -- RUN_GRAPH_ARGS..."
    cls = importlib.import_module(NODES[node]).NODE
    step = cls.on_step
    seconds = float(at)

    def on_step(self: Any, info: Any, inbox: Any) -> None:
        if info.stamp_s >= seconds - 1e-9:
            raise RuntimeError(f"deliberate crash at {at} s")
        step(self, info, inbox)

    cls.on_step = on_step
    return run_graph.main(rest)


if __name__ == "__main__":
    sys.exit(main())

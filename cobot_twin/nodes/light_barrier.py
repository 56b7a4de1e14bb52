"""Entry point of the light barrier twin (cobot_twin.nodes.sensor_nodes)."""

from cobot_twin.nodes.sensor_nodes import LightBarrierNode as NODE
from cobot_twin.nodes.sensor_nodes import barrier_main, build_parser

__all__ = ["NODE", "build_parser", "main"]
main = barrier_main

if __name__ == "__main__":
    raise SystemExit(main())

"""Entry point of the laser scanner twin (cobot_twin.nodes.sensor_nodes)."""

from cobot_twin.nodes.sensor_nodes import LaserScannerNode as NODE
from cobot_twin.nodes.sensor_nodes import build_parser, laser_main

__all__ = ["NODE", "build_parser", "main"]
main = laser_main

if __name__ == "__main__":
    raise SystemExit(main())

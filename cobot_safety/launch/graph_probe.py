"""The launcher's own view of the ROS graph, through a hidden rclpy node.

rclpy's signal handlers stay uninstalled here: the supervisor owns SIGINT and
SIGTERM, and must see them to pass them on to the children.
"""

from __future__ import annotations

import os

from cobot_safety.launch.child_env import ros_isolation


class RclpyGraphProbe:
    """Lists the nodes visible on one domain. The graph cache is filled by the
    middleware's discovery threads, so no spinning is needed to read it."""

    def __init__(self, domain_id: int) -> None:
        # Discover on the same range as the children, which get these variables.
        for key, value in ros_isolation(domain_id, os.environ).items():
            if key != "ROS_DOMAIN_ID":
                os.environ.setdefault(key, value)
        import rclpy
        from rclpy.context import Context
        from rclpy.signals import SignalHandlerOptions

        self._context = Context()
        rclpy.init(
            context=self._context,
            domain_id=domain_id,
            signal_handler_options=SignalHandlerOptions.NO,
        )
        # A leading underscore marks a hidden node in ROS 2 tools.
        self._node = rclpy.create_node(
            f"_cobot_launcher_{os.getpid()}",
            context=self._context,
            enable_rosout=False,
            start_parameter_services=False,
        )
        self.own_name = self._node.get_fully_qualified_name()

    def visible_nodes(self) -> set[str]:
        names = set()
        for name, namespace in self._node.get_node_names_and_namespaces():
            fq = namespace.rstrip("/") + "/" + name
            if fq != self.own_name:
                names.add(fq)
        return names

    def close(self) -> None:
        self._node.destroy_node()
        self._context.try_shutdown()

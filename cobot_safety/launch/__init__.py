"""A launcher for ROS 2 node processes, since PyPI has no `ros2 launch`.

The core (spec, domain, child_env, output, children, signals, discovery,
shutdown, result, supervisor) imports no ROS; only graph_probe talks to the
ROS graph, and the supervisor takes it as a parameter, so the process
handling is testable on its own.
"""

from cobot_safety.launch.domain import DomainLease, DomainUnavailableError, lease_domain_id
from cobot_safety.launch.result import LaunchOptions, LaunchResult
from cobot_safety.launch.spec import NodeSpec, SpecError, module_node
from cobot_safety.launch.supervisor import run_launch

__all__ = [
    "DomainLease",
    "DomainUnavailableError",
    "LaunchOptions",
    "LaunchResult",
    "NodeSpec",
    "SpecError",
    "lease_domain_id",
    "module_node",
    "run_launch",
]

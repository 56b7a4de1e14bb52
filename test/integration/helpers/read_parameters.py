"""Reads a node's parameters over its parameter services, as ``ros2 param get`` does.

``python -m read_parameters NODE NAME...`` prints one JSON line:
``{"values": {name: value}, "read_only": {name: bool}}``; exit 1 if the node's
services do not appear within ``--timeout`` seconds.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import rclpy
from rcl_interfaces.srv import DescribeParameters, GetParameters
from rclpy.parameter import parameter_value_to_python


def call(node: Any, client: Any, request: Any, timeout_s: float) -> Any:
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout_s)
    if future.result() is None:
        raise TimeoutError(f"{client.srv_name}: no answer within {timeout_s} s")
    return future.result()


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("node")
    parser.add_argument("names", nargs="+")
    parser.add_argument("--timeout", type=float, default=30.0)
    args = parser.parse_args()
    rclpy.init()
    node = rclpy.create_node("parameter_reader")
    try:
        get = node.create_client(GetParameters, f"/{args.node}/get_parameters")
        describe = node.create_client(DescribeParameters, f"/{args.node}/describe_parameters")
        if not (get.wait_for_service(timeout_sec=args.timeout) and describe.wait_for_service(timeout_sec=args.timeout)):
            print(f"{args.node}: no parameter services within {args.timeout} s", file=sys.stderr)
            return 1
        values = call(node, get, GetParameters.Request(names=args.names), args.timeout).values
        described = call(node, describe, DescribeParameters.Request(names=args.names), args.timeout).descriptors
        print(json.dumps({"values": {n: parameter_value_to_python(v) for n, v in zip(args.names, values, strict=True)},
                          "read_only": {d.name: d.read_only for d in described}}), flush=True)
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    raise SystemExit(main())

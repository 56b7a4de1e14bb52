"""One seed per run, one independent random stream per node, derived the same way everywhere."""

from __future__ import annotations

import zlib

import numpy as np


def node_rng(seed: int, node: str) -> np.random.Generator:
    """The stream of node ``node`` in the run with ``seed``: independent of the other nodes'
    streams and of how many nodes there are, so adding a node changes no one else's draws."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(zlib.crc32(node.encode()),)))

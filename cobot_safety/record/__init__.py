"""Recording a run: the snooper node that writes the bag (snooper), the bags' type store and
metadata keys (bags), and the PNG snapshots of the cell (snapshots, which renders the twin)."""

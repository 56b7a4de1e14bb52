"""Hosting a run of the twin: the node graph, the three engines (separate processes, composed, direct in memory), faults, the summary."""

"""Hosting a run of the twin: the node graph, the two hosts (separate processes, composed), faults, the summary."""

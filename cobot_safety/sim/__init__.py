"""The lockstep simulation time: the protocol (pure), the clock, and the member every node of a run is."""

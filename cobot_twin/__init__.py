"""cobot_twin: digital twins of the work cell's actors and sensors (robot,
welder, operator, range finder, light barrier, process controller)."""

"""Topic names of the demo (the full graph takes them from config/)."""

DISTANCE_TOPIC = "distance_status"
SAFETY_MODE_REQUEST_TOPIC = "safety_mode_request"

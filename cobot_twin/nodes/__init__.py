"""The rclpy nodes of the twin: they only convert messages and call the cores."""

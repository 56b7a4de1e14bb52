"""The controller's interface to the cell: bindings of model values to messages, topics, conversions.

Pure Python: nothing here imports ROS.  The nodes use these functions to turn
messages into the controller's observation and its steps into messages.
"""

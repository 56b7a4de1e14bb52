"""Offline trace verification: recorded bags against metric temporal logic properties.

A pure core (no ROS; bags are read with rosbags): ``trace`` turns a bag into
variables over sim time, ``signals`` into the boolean signals the properties
name, ``properties`` loads the property file, ``check`` decides each property
with mtl, and ``run`` does it for whole bags.  ``python -m cobot_safety.verify``
is the command.
"""

"""Deploy on a real cell: `python -m cobot_safety.deploy --controller FILE`.

Starts the nodes a real cell needs from this project -- the safety controller,
the range classifier and the snooper (the recorder) -- live on the ROS clock,
all in this one process on one executor, against whatever drivers are on the
domain.  Nothing leads them: no clock node, no lockstep, no members to wait
for; they start at once and stop on Ctrl-C (SIGINT) or SIGTERM, and then the
bag is closed and renamed from its ``.partial`` name, complete.

The domain is the environment's ROS_DOMAIN_ID: a real cell has its own, so
nothing is leased here.  A policy table synthesised from other model files
than the loaded ones is refused (exit 2, both hashes named), as in run_graph,
unless ``--allow-model-mismatch``, which the bag's metadata records.

With ``--robot ur`` the ur_adapter and ur_location start too (before the recorder), against
whatever UR driver (ur_robot_driver) is on the domain: the adapter maps the controller's
safety modes onto the driver's services and wiring (config/ur.yaml), ur_location reports the
robot's location.  A driver service that is not there within the file's
startup_wait is an error naming it (exit 3), with no bag written.

The process controller is not offered: it is one of the twin's nodes
(cobot_twin), and this module imports neither the twin nor pybullet, so that a
cell's computer needs neither.  A cell's own process control drives the devices.

With ``--verify`` the complete bag is checked at the end against the properties a
real cell can observe (config/properties/real-cell.yaml, or ``--props FILE``), on the
deployment's own topic names; with ``--monitor`` the online monitor checks the same
properties while the cell runs (monitor/verdicts, /diagnostics), in a process of its
own, so that it can neither stop nor delay the safety controller.  The file is read
and checked before anything starts.

Exit status: 0 stopped by a signal, the bag complete (and, with --verify, every
property passed); 1 (--verify) a property failed, stayed open, or needs a topic the
bag lacks; 2 bad input (a missing or unreadable table, a table of another model, a
bad --interface, --remap or --props, a bag path that exists), with nothing written;
3 (--robot ur) the UR driver missing.
"""

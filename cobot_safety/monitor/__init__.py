"""Online runtime verification: the runtime properties checked while the cell runs, with the verifier's verdicts.

A pure core (no ROS): ``online_signals`` builds the verifier's signals message
by message, ``fragment`` says how each property is decided online (and refuses
what cannot be), ``semantics`` is mtl's discrete semantics on a window of
change points, ``decide`` keeps each property's open state, ``core`` ties them
together.  ``replay`` feeds a bag through it; ``node`` hosts it in the graph;
``python -m cobot_safety.monitor --replay BAG`` is the command.
"""

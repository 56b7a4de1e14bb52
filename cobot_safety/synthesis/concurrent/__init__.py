"""The multi-event-concurrent controller design: every option is a nondeterministic choice of the MDP.

The turn-based design (:mod:`cobot_safety.synthesis.generation.generator`) fixes the
controller's choices with decision constants and lets plant and controller
take turns.  In this design, the one the original tool YAP uses by default
and the paper's Table 4 studies, the controller is a PRISM module that runs
concurrently with the plant's and synchronises with the actors on activity
switches; which option it takes is left to the scheduler, so the policy
comes out of multi-objective synthesis.  See
``config/workcell/increments/YAP-SEMANTICS.md`` for the rules reproduced here.
"""

"""The multi-event-concurrent model format: a risk model and its process of concurrent modules.

``types`` holds what a loaded model is, ``process`` the concurrent process
format and its loader, ``checks`` the checks of a whole model, ``loader``
the entry point ``load_concurrent_risk``.  It mirrors
:mod:`cobot_safety.synthesis.concurrent`, which generates the MDP from it.
"""

"""Search: choosing a controller from the design space and extracting its policy.

``pareto`` is the NSGA-II search of Formula (6) and its Pareto front,
``pareto_report`` writes the front, its plot and the choice; ``policy`` extracts the chosen controller's
policy table from an optimal scheduler.
"""

"""Generation: the turn-based controller design space as a PRISM-language model (Algorithm 1).

``generator`` composes the model from the process and the risk model:
``constants_and_formulas`` writes its head, ``controller_commands`` the
controller's commands, ``rewards`` the reward sections, all through
``writer``.  ``design_space`` and ``configuration`` name the controllers the
model can be instantiated with; ``gradient`` resolves an option's targets
from the risk gradient.  Nothing here talks to Storm.
"""

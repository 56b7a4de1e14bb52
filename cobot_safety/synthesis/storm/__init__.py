"""Storm: building the generated models and checking properties on them (through stormpy).

``engine`` parses, builds and checks a model with decision constants;
``family`` builds one model for many configurations; ``evaluate`` computes
their figures (Table 6, Formula 3) and ``check`` the well-formedness and
correctness report (Table 3).  ``mdp`` is Storm on an MDP whose options are
the scheduler's (the paper's MDP setting, Table 4).
"""

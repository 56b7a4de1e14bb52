"""The studies: Table 4's seven increments (``increments``, ``scale`` and its command and
report) and a stress family beyond the paper (``stress``).
"""

"""Pure cores of the twin: step functions with time and seeded randomness passed in; pybullet behind a small protocol."""

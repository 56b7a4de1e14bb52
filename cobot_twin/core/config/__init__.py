"""The twin's configuration files, one loader each: the cell's geometry (cell), the twin's
timing (timing), the safety modes' limits (safety_modes); and the configuration folder
extended with them (folder)."""

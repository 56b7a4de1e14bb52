# Increment 03: the process of 02, unchanged.
format: cobot-concurrent-process-model
version: 1
extends: ../02/process.yaml

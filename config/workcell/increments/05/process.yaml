# Increment 05: the process of 04, unchanged.
format: cobot-concurrent-process-model
version: 1
extends: ../04/process.yaml

# Increments 04-07: the process of 01 (three notifications; the operator
# leaves when done or when asked to).
format: cobot-concurrent-process-model
version: 1
extends: ../01/process.yaml

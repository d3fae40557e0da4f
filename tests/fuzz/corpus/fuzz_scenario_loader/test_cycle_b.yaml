name: b
extends: cycle_a.yaml

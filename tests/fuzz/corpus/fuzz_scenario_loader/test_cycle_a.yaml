extends: cycle_b.yaml
name: a

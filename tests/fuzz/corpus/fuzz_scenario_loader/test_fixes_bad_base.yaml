extends: bad_base.yaml
analysis:
  lambda: 0.5

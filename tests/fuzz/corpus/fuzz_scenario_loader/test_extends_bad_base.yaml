extends: bad_base.yaml
name: child

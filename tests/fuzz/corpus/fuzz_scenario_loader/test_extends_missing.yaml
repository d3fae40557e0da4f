name: child
extends: does_not_exist.yaml

# Derives from base.yaml: maps merge key by key, scalars replace.
extends: base.yaml
name: variant
plant:
  motor:
    armature_resistance: 2.0

# Relative to this file's folder, not the working folder.
extends: ../variant.yaml
seed: 9

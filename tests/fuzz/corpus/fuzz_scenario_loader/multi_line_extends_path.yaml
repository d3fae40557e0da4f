l]a=e: ycle.„
extends: ha20?1_synqh.yaml

  Huataml

extends: ./cycle_self.yaml

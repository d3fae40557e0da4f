extends: malformed.yaml

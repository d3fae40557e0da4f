extends: fuzzed.yaml

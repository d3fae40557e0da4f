extends: base.yaml
name: child
step_response:
  duration: 0

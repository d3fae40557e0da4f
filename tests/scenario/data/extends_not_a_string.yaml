extends: [base.yaml]

gait:
  steps: 8.5
  step_length: abc
  type: Static

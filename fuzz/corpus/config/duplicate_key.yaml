gait:
  steps: 8
  steps: 9

gait:
  steps: [1, 2]

gait.steps: 4
gait:
  steps: 5

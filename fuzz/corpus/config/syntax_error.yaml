gait:
  steps: 8
  type: [static

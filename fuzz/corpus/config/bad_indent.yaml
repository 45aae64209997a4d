gait:
  steps: 8
 bad: 1

body:
  mass: 500
gait:
  steps: 0

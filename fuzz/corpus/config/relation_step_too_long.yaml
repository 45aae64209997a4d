body:
  height: 1.0
gait:
  step_length: 0.32

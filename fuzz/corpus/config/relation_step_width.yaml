body:
  height: 1.0
gait:
  step_length: 0.2
  step_width: 0.4

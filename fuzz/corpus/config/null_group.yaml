gait:
  # steps: 3
control:

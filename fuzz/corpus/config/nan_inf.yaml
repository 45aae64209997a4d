gait:
  step_length: .nan
  half_period: .inf
ground:
  patch_start: 1e999

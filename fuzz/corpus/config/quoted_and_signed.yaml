gait:
  steps: "+8"
  step_length: '+0.2'
  step_width: 1.8e-1
ground:
  patch_start: -0
  patch_friction: -0.5

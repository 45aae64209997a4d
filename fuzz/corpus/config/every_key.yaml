body:
  height: 1.6
  mass: 60.5
  sex: female
gait:
  type: dynamic
  steps: 3
  step_length: 0.21
  step_width: 0.2
  half_period: 0.7
  double_support_ratio: 0.3
  swing_height: 0.07
  stand_time: 3
  rest_time: 4
  leg_extension: 0.9
ground:
  friction: 0.8
  patch_friction: 0.2
  patch_start: -2.5
  patch_length: 3
sim:
  timestep: 0.002
control:
  foot_moment: zero
  foot_moment_limit: 7
  task_kp: 300
  task_kd: 30
  posture_kp: 20
  posture_kd: 9

body:
  height: 2.5
  mass: 20
gait:
  steps: 2
  step_length: 0
  step_width: 0.6
  half_period: 10
  double_support_ratio: 0.999999
  swing_height: 0.3
  stand_time: 0
  rest_time: 30
  leg_extension: 0.99
ground:
  friction: 5
  patch_friction: 5
  patch_start: -1e300
  patch_length: 100
sim:
  timestep: 5e-3
control:
  foot_moment_limit: 0
  task_kp: 1e5
  task_kd: 1000
  posture_kp: 1e4
  posture_kd: 0

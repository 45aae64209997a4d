# Dynamic walking preset (the paper's fast gait).
#
# The ZMP stays inside the support polygon while the centre of mass moves ahead of it
# (ZMP preview control).
#   half period 0.5 s        = one step: double support + single support
#   double:single = 1:9      -> double_support_ratio 0.1 (0.05 s double, 0.45 s single)
#   16 steps of 0.3 m, sole centres 0.18 m apart, swing sole lifted 5 cm
#   stance-foot vertical moment left free (no yaw-moment constraint)
# Keys not listed keep their defaults; `armswing walk --help` lists every key.
gait:
  type: dynamic
  steps: 16
  step_length: 0.3         # m
  step_width: 0.18         # m
  half_period: 0.5         # s
  double_support_ratio: 0.1
  swing_height: 0.05       # m
control:
  foot_moment: free

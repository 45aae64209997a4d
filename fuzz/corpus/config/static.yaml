# Static walking preset (the paper's slow gait).
#
# Slow enough that the centre of mass comes to rest above the stance foot in single
# support; it moves from foot to foot in and around double support (ZMP preview control
# keeps the CoP inside the feet while it does).
#   half period 2.0 s        = one step: double support + single support
#   double:single = 2:3      -> double_support_ratio 0.4 (0.8 s double, 1.2 s single)
#   8 steps of 0.25 m, sole centres 0.18 m apart, swing sole lifted 5 cm
#   stance-foot vertical moment left free (no yaw-moment constraint)
# Keys not listed keep their defaults; `armswing walk --help` lists every key.
gait:
  type: static
  steps: 8
  step_length: 0.25        # m
  step_width: 0.18         # m
  half_period: 2.0         # s
  double_support_ratio: 0.4
  swing_height: 0.05       # m
control:
  foot_moment: free

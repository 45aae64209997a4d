# Human gait preset: heel strike to toe-off, near-straight knees, human timing from one speed.
#
# Walks 20 steps at 0.8-1.5 m/s today with the moment free (a 1.75 m, 73 kg body; also 1.95 m /
# 100 kg at 1.0 and 1.5 m/s, and a 1.55 m / 50 kg female at 1.0 m/s); 1.7 m/s, and the female at
# 1.5 m/s, fall in the first steps, a foot rolling onto its corners. The preset keeps 1.0 m/s, not yet a
# person's preferred 1.3 (docs/human_gait.md).
#
#   gait.speed 1.0 m/s      step length and half period from the human stride time (Grieve 1968,
#                           scaled to body.height by dynamic similarity): 0.62 m steps every
#                           0.62 s for a 1.75 m body
#   double_support_ratio    0.2: double support is 10 % of the stride at each foot transfer
#   step_width 0.1 m        between the sole centres (people: 0.08-0.12 m)
#   feet: roll              heel strike 15° toe-up, foot flat, heel rise, toe-off 50° toe-down
#   hip_height: legs        the pelvis-height task follows the height the legs reach with the
#                           knees bent 10° (no commanded crouch); standing at leg_extension 0.99
#   20 steps; stance-foot vertical moment left free (held at zero it walks 1.0, 1.1 and 1.3 m/s
#                           too); pelvis and chest keep the paper's orientation tasks
#                           (control.chest_yaw: hold)
# One set of gains for every speed and body. Keys not listed keep their defaults.
gait:
  type: dynamic
  speed: 1.0               # m/s
  steps: 20
  step_width: 0.1          # m
  double_support_ratio: 0.2
  swing_height: 0.05       # m
  leg_extension: 0.99
  feet: roll
  heel_strike: 15          # deg
  toe_off: 50              # deg
  hip_height: legs
  knee_flex: 10            # deg
control:
  foot_moment: free


gait.steps: 4
ground.patch_friction: -1
control.foot_moment: limit
control.foot_moment_limit: 1000

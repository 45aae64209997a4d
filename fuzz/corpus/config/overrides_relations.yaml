body:
  height: 1.0
#--set
body.height=2.0
gait.step_length=0.6
gait.step_width=0.04

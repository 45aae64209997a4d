gait:
  steps: 8
#--set
gait.steps=12
 gait.step_length = 0.2 
body.sex=female
control.foot_moment=limit
sim.timestep=1e-3

# overrides only
#--set
gait.step_length=

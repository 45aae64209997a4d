# overrides only
#--set
gait.steps8

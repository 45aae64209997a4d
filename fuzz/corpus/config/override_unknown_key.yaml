# overrides only
#--set
gait.stpes=8
steps=8

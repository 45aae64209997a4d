# overrides only
#--set
 = 

perturb:
  force: 60
  direction: forward
  time: 4.1
  duration: 0.1
  body: pelvis
#--set
perturb.direction=back
perturb.body=head

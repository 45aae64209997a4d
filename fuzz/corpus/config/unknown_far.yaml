gait:
  wobble: 1

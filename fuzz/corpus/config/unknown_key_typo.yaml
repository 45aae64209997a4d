gait:
  stpes: 8

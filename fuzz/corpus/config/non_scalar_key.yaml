? [a, b]
: 1
gait:
  ? {x: 1}
  : 2

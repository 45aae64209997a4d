gait:
  steps:
body: ~

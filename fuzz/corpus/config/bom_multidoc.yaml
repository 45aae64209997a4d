gait:
  steps: 8
---
body:
  mass: 70
...

gait:
  type: static
  steps: 8
﻿
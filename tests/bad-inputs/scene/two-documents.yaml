scene:
  duration_s: 2
---
scene:
  duration_s: 3

display: {fps: 60}
---
display: {fps: 30}

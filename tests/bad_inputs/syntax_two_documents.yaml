name: x
robot: monoped
---
name: y

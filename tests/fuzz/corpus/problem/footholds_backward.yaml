# HyQ, thesis Table 3.1 task "backward": walk 30 cm backward (goal x, y = -0.3, 0 m).
# Simultaneous foothold and CoM optimization (thesis ch. 3, docs/formulation-zmp-footholds.md).
name: footholds_backward
formulation: zmp_footholds
robot: hyq
terrain: flat
goal:
  base: {pos: [-0.3, 0, nominal]}
zmp_footholds:               # the thesis' settings (§3.3.2); these are also the defaults
  initial_stance_duration: 1.5   # [s]
  step_duration: 0.7             # [s]
  margin: 0.08                   # [m]
  dt_zmp: 0.2                    # [s]
  dt_reachability: 0.3           # [s]
  walking_height: 0.58           # [m]

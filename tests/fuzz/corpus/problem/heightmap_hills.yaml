# HyQ walking 2.4 m in 3 s over a 25 cm hill with a cross slope (CSV height map,
# terrains/hills.csv).
name: heightmap_hills
robot: hyq
terrain: ../terrains/hills.yaml
duration: 3.0
goal:
  base: {pos: [2.4, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 5}

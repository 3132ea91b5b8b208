# ANYmal walking 2.1 m in 2.4 s over rough ground (a 16-bit PNG height map, terrains/rough.png).
name: heightmap_rough
robot: anymal
terrain: ../terrains/rough.yaml
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4}

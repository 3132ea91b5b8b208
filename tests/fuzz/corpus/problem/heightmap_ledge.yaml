# ANYmal walking 2.1 m in 2.4 s up a 12 cm ledge (CSV height map, terrains/ledge.csv).
name: heightmap_ledge
robot: anymal
terrain: ../terrains/ledge.yaml
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4}

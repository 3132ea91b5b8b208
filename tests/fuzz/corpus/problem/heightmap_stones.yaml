# ANYmal walking 2.1 m in 2.4 s along a stone ford: stepping stones 6 cm above their bed
# (CSV height map, terrains/stones.csv; feet may land on the stones or in the gaps).
name: heightmap_stones
robot: anymal
terrain: ../terrains/stones.yaml
duration: 2.4
goal:
  base: {pos: [2.1, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4}

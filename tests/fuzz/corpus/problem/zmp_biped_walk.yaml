# Biped with square feet (10 cm x 8 cm) walking 0.8 m, 4 steps per foot, double support
# enforced as the hull of both feet (thesis Fig. 4.3).
name: zmp_biped_walk
formulation: zmp_vertex
robot:
  name: biped_square_feet
  mass: 20
  inertia: [[1.209, -0.005, 0.19], [-0.005, 5.583, 0.012], [0.19, 0.012, 6.056]]
  feet:
    - {name: L, nominal: [0, 0.20, -0.65]}
    - {name: R, nominal: [0, -0.20, -0.65]}
  range_of_motion: [0.25, 0.15, 0.15]
  max_normal_force: 1000
  foot_vertices: [[0.05, 0.04], [-0.05, 0.04], [-0.05, -0.04], [0.05, -0.04]]
terrain: flat
duration: 3.2
goal:
  base: {pos: [0.8, 0, nominal]}
gait: {pattern: walk, steps_per_foot: 4}
zmp_vertex: {poly_duration: 0.05, cop_dt: 0.02}

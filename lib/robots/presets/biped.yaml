# Biped: the public TOWR biped model (towr-facts.md).
# Robot YAML contract: see docs/yaml-reference.md, section "Robot YAML".
name: biped
mass: 20                                     # [kg]
# [kg m^2] at the CoM, base frame; Ixx 1.209, Iyy 5.583, Izz 6.056, Ixy 0.005, Ixz -0.190, Iyz -0.012
inertia: [[1.209, -0.005, 0.19], [-0.005, 5.583, 0.012], [0.19, 0.012, 6.056]]
feet:                                        # order is the output order
  - {name: L, nominal: [0.0, 0.20, -0.65]}   # [m] base frame
  - {name: R, nominal: [0.0, -0.20, -0.65]}
range_of_motion: [0.25, 0.15, 0.15]          # [m] box half-extents around nominal, base frame
max_normal_force: 1000                       # [N]
foot_vertices: [[0, 0]]                      # [m] point feet
visual:                                      # picture only
  leg_lengths: [0.35, 0.35]                  # [m] thigh, shank (reach 0.70 > 0.65)
  body_size: [0.3, 0.5, 0.3]                 # [m] box x, y, z
  mesh: builtin:biped.obj                    # body mesh lib/robots/meshes/biped.obj (compiled in)
  mesh_scale: 1.0
  mesh_offset: [0, 0, 0]

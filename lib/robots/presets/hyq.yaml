# HyQ (IIT): the public TOWR HyQ model (towr-facts.md).
# Robot YAML contract: see docs/yaml-reference.md, section "Robot YAML".
name: hyq
mass: 83                                     # [kg]
# [kg m^2] at the CoM, base frame; Ixx 4.26, Iyy 8.97, Izz 9.88, Ixy -0.0063, Ixz 0.193, Iyz 0.0126
inertia: [[4.26, 0.0063, -0.193], [0.0063, 8.97, -0.0126], [-0.193, -0.0126, 9.88]]
feet:                                        # order is the output order
  - {name: LF, nominal: [0.31, 0.29, -0.58]}   # [m] base frame
  - {name: RF, nominal: [0.31, -0.29, -0.58]}
  - {name: LH, nominal: [-0.31, 0.29, -0.58]}
  - {name: RH, nominal: [-0.31, -0.29, -0.58]}
range_of_motion: [0.25, 0.20, 0.10]          # [m] box half-extents around nominal, base frame
max_normal_force: 1000                       # [N]
foot_vertices: [[0, 0]]                      # [m] point feet
visual:                                      # picture only
  leg_lengths: [0.35, 0.35]                  # [m] thigh, shank (reach 0.70 > 0.58)
  body_size: [0.75, 0.45, 0.15]              # [m] box x, y, z
  mesh: builtin:hyq.obj                      # body mesh lib/robots/meshes/hyq.obj (compiled in)
  mesh_scale: 1.0
  mesh_offset: [0, 0, 0]

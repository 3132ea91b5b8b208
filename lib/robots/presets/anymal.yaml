# ANYmal (ANYbotics): the public TOWR ANYmal model (towr-facts.md).
# Robot YAML contract: see docs/yaml-reference.md, section "Robot YAML".
name: anymal
mass: 29.5                                   # [kg]
# [kg m^2] at the CoM, base frame;
# Ixx 0.946438, Iyy 1.94478, Izz 2.01835, Ixy 0.000938112, Ixz -0.00595386, Iyz -0.00146328
inertia: [[0.946438, -0.000938112, 0.00595386],
          [-0.000938112, 1.94478, 0.00146328],
          [0.00595386, 0.00146328, 2.01835]]
feet:                                        # order is the output order
  - {name: LF, nominal: [0.34, 0.19, -0.42]}   # [m] base frame
  - {name: RF, nominal: [0.34, -0.19, -0.42]}
  - {name: LH, nominal: [-0.34, 0.19, -0.42]}
  - {name: RH, nominal: [-0.34, -0.19, -0.42]}
range_of_motion: [0.15, 0.10, 0.10]          # [m] box half-extents around nominal, base frame
max_normal_force: 1000                       # [N]
foot_vertices: [[0, 0]]                      # [m] point feet
visual:                                      # picture only
  leg_lengths: [0.25, 0.25]                  # [m] thigh, shank (reach 0.50 > 0.42)
  body_size: [0.6, 0.3, 0.15]                # [m] box x, y, z
  mesh: builtin:anymal.obj                   # body mesh lib/robots/meshes/anymal.obj (compiled in)
  mesh_scale: 1.0
  mesh_offset: [0, 0, 0]

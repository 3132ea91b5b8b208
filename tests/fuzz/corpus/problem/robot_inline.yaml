name: inline
robot:
  # Monoped (hopper): the public TOWR monoped model (towr-facts.md).
  # Robot YAML contract: see docs/yaml-reference.md, section "Robot YAML".
  name: m
  mass: 20                                     # [kg]
  # [kg m^2] at the CoM, base frame; Ixx 1.2, Iyy 5.5, Izz 6.0, Ixy 0, Ixz -0.2, Iyz -0.01
  inertia: [[1.2, 0.0, 0.2], [0.0, 5.5, 0.01], [0.2, 0.01, 6.0]]
  feet:                                        # order is the output order
    - {name: F, nominal: [0.0, 0.0, -0.58]}    # [m] base frame
  range_of_motion: [0.25, 0.15, 0.2]           # [m] box half-extents around nominal, base frame
  max_normal_force: 1000                       # [N]
  foot_vertices: [[0, 0]]                      # [m] point foot
  visual:                                      # picture only
    leg_lengths: [0.3, 0.3]                    # [m] thigh, shank (reach 0.6 > 0.58)
    body_size: [0.3, 0.3, 0.2]                 # [m] box x, y, z
    mesh: null
    mesh_scale: 1.0
    mesh_offset: [0, 0, 0]
  
duration: 2.4
gait:
  phases:
    F: {contact_at_start: true, durations: [0.4, 0.2, 0.4, 0.2, 0.4, 0.2, 0.6]}

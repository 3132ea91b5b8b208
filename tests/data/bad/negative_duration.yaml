robot: biped
terrain: gap
duration: -0.1

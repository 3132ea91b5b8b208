name: x
robot: monoped
terrain: {type: flat, friction: -0.5}

name: x
robot: monoped
terrain: flatt

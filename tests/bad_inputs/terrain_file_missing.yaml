name: x
robot: monoped
terrain: data/no_such_terrain.yaml

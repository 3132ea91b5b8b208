name: x
robot: anymal
terrain: {type: heightmap, file: data/no_such_map.csv, origin: [-1, -1], resolution: 0.1}

name: x
robot: anymal
terrain: {type: heightmap, file: data/flat6x6.csv, origin: [-1, -1], resolution: 0}

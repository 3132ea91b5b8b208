name: x
robot: anymal
terrain: {type: heightmap, file: data/ragged.csv, origin: [-1, -1], resolution: 0.5}

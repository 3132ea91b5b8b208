name: x
robot: anymal
terrain: {type: heightmap, file: ../terrains/hills.csv, origin: [-1, -1], resolution: 0.5}
duration: 2.0
goal: {base: {pos: [2.5, 0, nominal]}}

--set terrain={type: heightmap, file: ../terrains/stones.csv, origin: [-1, -1.2], resolution: 0.02}
robot: anymal
goal: {base: {pos: [1, 0, nominal]}}

name: x
robot: anymal
terrain: {type: heightmap, file: data/flat6x6.csv, origin: [-1, -1], resolution: 0.5}
duration: 2.0
initial: {base: {pos: [0, -1.5, nominal]}}
goal: {base: {pos: [1, 0, nominal]}}

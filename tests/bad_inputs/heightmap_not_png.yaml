name: x
robot: anymal
terrain: {type: heightmap, file: data/not_a_png.png, origin: [-1, -1], resolution: 0.5}

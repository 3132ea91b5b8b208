# A height-map terrain file (tests): `file` is relative to this file.
type: heightmap
file: heightmap_small.csv
origin: [-0.5, -0.5]
resolution: 0.25
z_scale: 2.0
z_offset: -0.1

name: "x
robot: monoped

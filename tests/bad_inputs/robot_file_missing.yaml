name: x
robot: data/no_such_robot.yaml

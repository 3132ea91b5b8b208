name: x
robot: hyq
gait: {pattern: gallopp}

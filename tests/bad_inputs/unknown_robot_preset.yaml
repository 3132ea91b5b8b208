name: x
robot: anymall

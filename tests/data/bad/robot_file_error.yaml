# The error is inside the robot file this names.
robot: robot_negative_mass.yaml

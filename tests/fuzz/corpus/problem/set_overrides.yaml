--set goal.base.pos=[1.5,0,nominal]
--set gait.steps_per_foot=3
--set robot.mass=30
name: set
robot: hyq
duration: 2.0

# A terrain file (tests): a lower, longer block.
type: block
start: 0.5
length: 2.0
height: 0.2
ramp: 0.05
friction: 0.7

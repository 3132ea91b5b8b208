name: x
goal:
	base: {pos: [1, 0, nominal]}

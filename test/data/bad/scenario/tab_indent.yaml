grid:
	- "."

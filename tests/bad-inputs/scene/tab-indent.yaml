duration_s: 2
	noodles: {}

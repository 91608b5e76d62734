duration_s: 2
noodles: {count: [1, 2

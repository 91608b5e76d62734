scene: [1, 2

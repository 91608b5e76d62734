model:
  pan: {grid_points_across: 1024}

display: {width_px: 1e400}
model: {grid_points_across: 100000}

display: {width_px: 8192, height_px: 8192}

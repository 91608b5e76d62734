scene:
  duration_s: 1e400

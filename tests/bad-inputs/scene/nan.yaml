scene:
  duration_s: .nan

scene:
  duration_s: 2
  duratoin_s: 3

scene:
  nmae: typo
  "a\nb": 1

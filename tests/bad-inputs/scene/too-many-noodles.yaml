noodles:
  count: 100000000

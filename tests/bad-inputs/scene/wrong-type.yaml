noodles:
  count: many

noodles: {count: 1000000, masses_per_noodle: 50, length_m: 2}
tools:
  - {kind: chopstick, path: {kind: circle}}
  - {kind: chopstick, path: {kind: random_walk}}

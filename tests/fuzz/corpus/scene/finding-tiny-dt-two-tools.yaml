solver: {dt_s: 1e-9}
tools:
  - {kind: chopstick, path: {kind: circle}}
  - {kind: chopstick, path: {kind: circle}}

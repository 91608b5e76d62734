name: s
clips:
  - {name: a, scene: ../scene/missing.yaml, motion: {kind: rest}}

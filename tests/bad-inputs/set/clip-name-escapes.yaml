name: s
clips:
  - {name: ../../etc, scene: ../scene/empty.yaml, motion: {kind: rest}}
